// The URScript of one move: the program's literal text, the registers it writes, numbers that
// read back exactly, and every bad value refused by name.
#include "urscript/move_script.h"

#include <cstdlib>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace busboy {
namespace {

using ::testing::HasSubstr;

TEST(MoveScript, AMovejProgramSaysWhenItStartsAndWhenItArrives) {
  const std::string s = movejProgram(
      17, JointVector{0.5, -1.95, -0.9, -1.85, 1.5707963267948966, -1.05}, {1.4, 1.05});
  EXPECT_EQ(s,
            "def busboy_move_17():\n"
            "  write_output_integer_register(24, 17)\n"
            "  movej([0.5, -1.95, -0.9, -1.85, 1.5707963267948966, -1.05], a=1.4, v=1.05)\n"
            "  write_output_integer_register(25, 17)\n"
            "end\n");
}

TEST(MoveScript, AMovelProgramSendsThePoseAsAnAxisAngleVector) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.1, -0.42, 0.3);
  pose.linear() = Eigen::AngleAxisd(3.141592653589793, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const std::string s = movelProgram(3, pose, {1.2, 0.25});
  EXPECT_THAT(s,
              HasSubstr("  movel(p[0.1, -0.42, 0.3, 3.141592653589793, 0, 0], a=1.2, v=0.25)\n"));
  EXPECT_THAT(s, HasSubstr("write_output_integer_register(25, 3)"));
  EXPECT_EQ(stopProgram(2.0), "def busboy_stop():\n  stopj(2)\nend\n");
}

TEST(MoveScript, NumbersReadBackToTheSameDouble) {
  for (const double v : {0.1, -1.9520081196502188, 1e-9, 123456.789, -0.0}) {
    EXPECT_EQ(std::strtod(scriptNumber(v).c_str(), nullptr), v) << scriptNumber(v);
  }
}

TEST(MoveScript, BadValuesAreRefusedByName) {
  const JointVector q{0, 0, 0, 0, 0, 0};
  try {
    movejProgram(1, JointVector{0, 0, std::nan(""), 0, 0, 0}, {1.4, 1.05});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("movej joint 3 is"));
  }
  try {
    movejProgram(1, q, {1.4, 0.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("movej: acceleration 1.4 and speed 0 must both be positive"));
  }
  EXPECT_THROW(movejProgram(0, q, {1.4, 1.05}), std::invalid_argument);
  EXPECT_THROW(stopProgram(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace busboy
