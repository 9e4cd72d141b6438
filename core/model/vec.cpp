#include "model/vec.h"

#include <numbers>

namespace busboy {

namespace {

// Series for |r| <= pi/4; the terms beyond x^17 are below 1e-17.
double seriesSin(double r) {
  const double r2 = r * r;
  double term = r;
  double sum = r;
  for (int k = 1; k <= 8; ++k) {
    term *= -r2 / static_cast<double>((2 * k) * (2 * k + 1));
    sum += term;
  }
  return sum;
}

double seriesCos(double r) {
  const double r2 = r * r;
  double term = 1.0;
  double sum = 1.0;
  for (int k = 1; k <= 8; ++k) {
    term *= -r2 / static_cast<double>((2 * k - 1) * (2 * k));
    sum += term;
  }
  return sum;
}

}  // namespace

Vec2 stableDirection(double theta) {
  constexpr double kHalfPi = 0.5 * std::numbers::pi;
  const double quarter_turns = std::nearbyint(theta / kHalfPi);
  const double r = theta - quarter_turns * kHalfPi;
  const double s = seriesSin(r);
  const double c = seriesCos(r);
  switch (static_cast<long long>(quarter_turns) & 3) {
    case 0: return {c, s};
    case 1: return {-s, c};
    case 2: return {-c, -s};
    default: return {s, -c};
  }
}

double wrapAngle(double theta) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(theta, kTwoPi);
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  if (wrapped > std::numbers::pi) wrapped -= kTwoPi;
  return wrapped;
}

double wrapAxisAngle(double theta) {
  double wrapped = std::fmod(theta, std::numbers::pi);
  if (wrapped < 0.0) wrapped += std::numbers::pi;
  if (wrapped >= std::numbers::pi) wrapped -= std::numbers::pi;
  return wrapped;
}

}  // namespace busboy
