#include "kinematics/ur_parameters.h"

#include <numbers>

namespace busboy {
namespace {

UrParameters withUrAxes(std::string name, double d1, double a2, double a3, double d4, double d5,
                        double d6) {
  UrParameters p;
  p.name = std::move(name);
  p.d = {d1, 0.0, 0.0, d4, d5, d6};
  p.a = {0.0, a2, a3, 0.0, 0.0, 0.0};
  p.alpha = {std::numbers::pi / 2.0,  0.0, 0.0, std::numbers::pi / 2.0,
             -std::numbers::pi / 2.0, 0.0};
  p.lower.fill(-2.0 * std::numbers::pi);
  p.upper.fill(2.0 * std::numbers::pi);
  p.max_speed.fill(std::numbers::pi);
  return p;
}

}  // namespace

UrParameters ur5Parameters() {
  return withUrAxes("ur5", 0.089159, -0.42500, -0.39225, 0.10915, 0.09465, 0.0823);
}

UrParameters ur5eParameters() {
  return withUrAxes("ur5e", 0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996);
}

}  // namespace busboy
