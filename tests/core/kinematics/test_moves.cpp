// Trapezoidal profiles and the two URScript moves: durations against the closed form, sampled
// trajectories against their geometry.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "execution/cell_motion.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/moves.h"
#include "kinematics/trapezoid.h"
#include "kinematics_test_support.h"

namespace busboy {
namespace {

using test::kPi;
using ::testing::HasSubstr;

TEST(Trapezoid, CruisingDurationMatchesTheClosedForm) {
  const Trapezoid t(1.0, 1.4, 1.05);  // v^2 / a = 0.7875 <= 1.0: reaches v
  EXPECT_NEAR(t.duration(), 1.0 / 1.05 + 1.05 / 1.4, 1e-12);
  EXPECT_NEAR(t.duration(), 1.7023809523809523, 1e-12);
  EXPECT_DOUBLE_EQ(t.peakSpeed(), 1.05);
  EXPECT_NEAR(t.accelerationTime(), 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(t.distance(), 1.0);
}

TEST(Trapezoid, ShortDistanceIsATriangle) {
  const Trapezoid t(0.1, 1.4, 1.05);
  EXPECT_NEAR(t.duration(), 2.0 * std::sqrt(0.1 / 1.4), 1e-12);
  EXPECT_NEAR(t.peakSpeed(), std::sqrt(1.4 * 0.1), 1e-12);
  EXPECT_LT(t.peakSpeed(), 1.05);
  EXPECT_NEAR(t.accelerationTime(), t.duration() / 2, 1e-12);
}

TEST(Trapezoid, ContinuousWhereTheTriangleBecomesATrapezoid) {
  const double a = 1.4;
  const double v = 1.05;
  const double edge = v * v / a;
  const Trapezoid below(edge * (1 - 1e-12), a, v);
  const Trapezoid at(edge, a, v);
  EXPECT_NEAR(below.duration(), 2 * v / a, 1e-9);
  EXPECT_NEAR(at.duration(), 2 * v / a, 1e-12);
}

TEST(Trapezoid, PositionProfile) {
  for (const double d : {0.0, 0.05, 0.1, 1.0, 3.0}) {
    const Trapezoid t(d, 1.4, 1.05);
    const double total = t.duration();
    EXPECT_DOUBLE_EQ(t.positionAt(0.0), 0.0) << d;
    EXPECT_NEAR(t.positionAt(total), d, 1e-12) << d;
    EXPECT_NEAR(t.positionAt(total / 2), d / 2, 1e-12) << d;
    EXPECT_DOUBLE_EQ(t.positionAt(-1.0), 0.0) << d;
    EXPECT_NEAR(t.positionAt(total + 1.0), d, 1e-12) << d;
    double previous = 0.0;
    constexpr int kSamples = 1000;
    for (int k = 1; k <= kSamples; ++k) {
      const double time = total * k / kSamples;
      const double s = t.positionAt(time);
      EXPECT_GE(s, previous - 1e-15) << "not monotone at " << time;
      // Never faster than the peak speed.
      EXPECT_LE(s - previous, t.peakSpeed() * total / kSamples + 1e-12) << time;
      EXPECT_NEAR(s + t.positionAt(total - time), d, 1e-12) << "not symmetric at " << time;
      previous = s;
    }
  }
}

TEST(Trapezoid, AcceleratesThenCruisesThenDecelerates) {
  const Trapezoid t(1.0, 1.4, 1.05);
  EXPECT_NEAR(t.positionAt(0.5), 0.5 * 1.4 * 0.25, 1e-12);
  const double ramp = 0.5 * 1.4 * 0.75 * 0.75;
  // Cruising from 0.75 s to T - 0.75 = 0.952 s.
  EXPECT_NEAR(t.positionAt(0.9), ramp + 1.05 * 0.15, 1e-12);
  EXPECT_NEAR(t.positionAt(t.duration() - 0.5), 1.0 - 0.5 * 1.4 * 0.25, 1e-12);
}

TEST(Trapezoid, ZeroDistanceTakesNoTime) {
  const Trapezoid t(0.0, 1.2, 0.25);
  EXPECT_DOUBLE_EQ(t.duration(), 0.0);
  EXPECT_DOUBLE_EQ(t.positionAt(1.0), 0.0);
}

TEST(Trapezoid, InvalidInputsThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Trapezoid(-0.1, 1.4, 1.05), std::invalid_argument);
  EXPECT_THROW(Trapezoid(nan, 1.4, 1.05), std::invalid_argument);
  EXPECT_THROW(Trapezoid(inf, 1.4, 1.05), std::invalid_argument);
  EXPECT_THROW(Trapezoid(1.0, 0.0, 1.05), std::invalid_argument);
  EXPECT_THROW(Trapezoid(1.0, -1.4, 1.05), std::invalid_argument);
  EXPECT_THROW(Trapezoid(1.0, 1.4, 0.0), std::invalid_argument);
  EXPECT_THROW(Trapezoid(1.0, nan, 1.05), std::invalid_argument);
  EXPECT_THROW(Trapezoid(1.0, 1.4, nan), std::invalid_argument);
}

TEST(JointMove, LeadingAxisSetsTheDurationAndAllJointsArriveTogether) {
  const RobotModel model = defaultCellRobot();
  const JointVector from{0.1, -1.5, 1.2, -1.0, -1.57, 0.3};
  const JointVector to{1.1, -1.0, 0.9, -1.0, -1.2, -0.5};  // joint 1 leads with 1.0 rad
  const JointMove move(model, from, to, MotionLimits{});
  EXPECT_NEAR(move.duration(), Trapezoid(1.0, 1.4, 1.05).duration(), 1e-12);
  EXPECT_NEAR(move.duration(), 1.0 / 1.05 + 1.05 / 1.4, 1e-12);
  EXPECT_EQ(move.from(), from);
  EXPECT_EQ(move.to(), to);
  EXPECT_LT(test::jointDistance(move.at(0.0), from), 1e-15);
  EXPECT_LT(test::jointDistance(move.at(move.duration()), to), 1e-12);
  EXPECT_LT(test::jointDistance(move.at(move.duration() + 5.0), to), 1e-12);
  for (int k = 1; k < 100; ++k) {
    const double t = move.duration() * k / 100.0;
    const JointVector q = move.at(t);
    const double lead = (q[0] - from[0]) / (to[0] - from[0]);
    EXPECT_GT(lead, 0.0);
    EXPECT_LT(lead, 1.0);
    for (std::size_t i = 0; i < kArmJoints; ++i) {
      if (to[i] == from[i]) {
        EXPECT_DOUBLE_EQ(q[i], from[i]);
      } else {
        EXPECT_NEAR((q[i] - from[i]) / (to[i] - from[i]), lead, 1e-12)
            << "joint " << i << " at " << t;
      }
    }
  }
}

TEST(JointMove, JointSpeedLimitCapsTheMoveSpeed) {
  UrParameters p = ur5Parameters();
  p.max_speed[4] = 0.5;  // slower than movej's 1.05 rad/s
  const RobotModel slow(p, Eigen::Isometry3d::Identity(), 0.16);
  const JointVector from{};
  const JointVector to{0, 2.0, 0, 0, 0, 0};
  EXPECT_NEAR(JointMove(slow, from, to, MotionLimits{}).duration(),
              Trapezoid(2.0, 1.4, 0.5).duration(), 1e-12);
  MotionLimits fast;
  fast.joint_speed = 3.0;  // above the UR5's pi rad/s
  EXPECT_NEAR(JointMove(defaultCellRobot(), from, to, fast).duration(),
              Trapezoid(2.0, 1.4, kPi).duration(), 1e-12);
}

TEST(JointMove, StandingStillTakesNoTime) {
  const JointVector q{0.1, -1.5, 1.2, -1.0, -1.57, 0.3};
  const JointMove move(defaultCellRobot(), q, q, MotionLimits{});
  EXPECT_DOUBLE_EQ(move.duration(), 0.0);
  EXPECT_EQ(move.at(0.0), q);
}

// A top-down start at `point` in the configuration the cell works in (the home pose's branch).
JointVector topDownStart(const RobotModel& model, const Eigen::Vector3d& point) {
  const CellMotion motion(model, defaultCell());
  const IkResult ik = inverseKinematics(model, topDownToolPose(point, 0.0));
  const auto q = solutionInBranch(model, ik, motion.branch(), motion.home());
  if (!q) throw std::runtime_error("test setup: start unreachable: " + ik.reason);
  return *q;
}

TEST(LinearMove, VerticalDescentOfTenCentimetres) {
  const RobotModel model = defaultCellRobot();
  const Eigen::Vector3d top(0.1, 0.0, 0.2);
  const Eigen::Vector3d bottom(0.1, 0.0, 0.1);
  const JointVector from = topDownStart(model, top);
  const Eigen::Isometry3d target = topDownToolPose(bottom, 0.0);
  const auto move = LinearMove::plan(model, from, target, MotionLimits{});
  ASSERT_TRUE(move.ok()) << move.reason;
  // v^2 / a = 0.0521 <= 0.1: a trapezoid, d / v + v / a.
  EXPECT_NEAR(move->duration(), 0.1 / 0.25 + 0.25 / 1.2, 1e-12);
  EXPECT_NEAR(move->duration(), Trapezoid(0.1, 1.2, 0.25).duration(), 1e-12);
  EXPECT_NEAR(move->length(), 0.1, 1e-12);
  EXPECT_EQ(move->from(), from);
  const Eigen::Isometry3d end = toolPose(model, move->to());
  EXPECT_LT(test::positionDistance(end, target), 1e-9);
  EXPECT_LT(test::rotationDistance(end.linear(), target.linear()), 1e-9);
  EXPECT_EQ(branchOf(model, move->to()), branchOf(model, from));

  EXPECT_LT((move->poseAt(0.0).translation() - top).norm(), 1e-9);
  EXPECT_LT((move->poseAt(move->duration()).translation() - bottom).norm(), 1e-12);
  const Trapezoid profile(0.1, 1.2, 0.25);
  for (int k = 0; k <= 200; ++k) {
    const double t = move->duration() * k / 200.0;
    const Eigen::Isometry3d pose = move->poseAt(t);
    const Eigen::Vector3d p = pose.translation();
    // On the segment, progressing along the trapezoid, still pointing down.
    EXPECT_LT(std::hypot(p.x() - 0.1, p.y()), 1e-6) << t;
    EXPECT_GE(p.z(), 0.1 - 1e-6);
    EXPECT_LE(p.z(), 0.2 + 1e-6);
    EXPECT_NEAR(p.z(), 0.2 - profile.positionAt(t), 1e-9) << t;
    EXPECT_LT(test::rotationDistance(pose.linear(), target.linear()), 1e-9) << t;
    // The joints between the IK checkpoints keep the tool within 1 mm of the line.
    const Eigen::Vector3d tool = toolPose(model, move->at(t)).translation();
    EXPECT_LT(std::hypot(tool.x() - 0.1, tool.y()), 1e-3) << t;
    EXPECT_GT(tool.z(), 0.1 - 1e-3);
    EXPECT_LT(tool.z(), 0.2 + 1e-3);
  }
}

// The form for a caller that knows the start pose and configuration plans the same line as
// the form that finds them, checkpoint for checkpoint; and it refuses what that one refuses.
TEST(LinearMove, AKnownStartPlansTheSameLine) {
  const RobotModel model = defaultCellRobot();
  const CellMotion motion(model, defaultCell());
  const Eigen::Vector3d start(0.05, -0.10, 0.15);
  const JointVector from = topDownStart(model, start);
  const Eigen::Isometry3d from_pose = topDownToolPose(start, 0.0);
  for (const Eigen::Vector3d& end :
       {Eigen::Vector3d(0.25, 0.10, 0.05), Eigen::Vector3d(-0.20, 0.15, 0.30),
        Eigen::Vector3d(0.05, -0.10, 0.05)}) {
    // Neither the lines (spaced 0.017 m) nor the turn of 0.73 rad (0.05 rad per checkpoint)
    // come to a whole number of checkpoints: at a whole number the last digit of the start
    // pose decides whether one more checkpoint is taken, and the joints between them differ.
    const Eigen::Isometry3d target = topDownToolPose(end, 0.73);
    const auto found = LinearMove::plan(model, from, target, MotionLimits{}, 0.017);
    const auto known =
        LinearMove::plan(model, from, from_pose, motion.branch(), target, MotionLimits{}, 0.017);
    ASSERT_TRUE(found.ok()) << found.reason;
    ASSERT_TRUE(known.ok()) << known.reason;
    EXPECT_NEAR(known->duration(), found->duration(), 1e-9);
    EXPECT_NEAR(known->length(), found->length(), 1e-9);
    for (int k = 0; k <= 20; ++k) {
      const double t = found->duration() * k / 20.0;
      for (std::size_t j = 0; j < kArmJoints; ++j)
        EXPECT_NEAR(known->at(t)[j], found->at(t)[j], 1e-9) << "joint " << j << " at " << t;
    }
  }
  const Eigen::Isometry3d far = topDownToolPose(Eigen::Vector3d(2.0, 0.0, 0.2), 0.0);
  EXPECT_FALSE(LinearMove::plan(model, from, far, MotionLimits{}).ok());
  EXPECT_FALSE(LinearMove::plan(model, from, from_pose, motion.branch(), far, MotionLimits{}).ok());
}

TEST(LinearMove, SidewaysLineStaysOnTheSegment) {
  const RobotModel model = defaultCellRobot();
  const Eigen::Vector3d a(-0.25, 0.2, 0.1);
  const Eigen::Vector3d b(0.25, -0.1, 0.05);
  const JointVector from = topDownStart(model, a);
  const auto move = LinearMove::plan(model, from, topDownToolPose(b, 0.0), MotionLimits{});
  ASSERT_TRUE(move.ok()) << move.reason;
  const double length = (b - a).norm();
  EXPECT_NEAR(move->duration(), Trapezoid(length, 1.2, 0.25).duration(), 1e-12);
  const Eigen::Vector3d u = (b - a) / length;
  for (int k = 0; k <= 100; ++k) {
    const double t = move->duration() * k / 100.0;
    const Eigen::Vector3d p = move->poseAt(t).translation();
    const double along = (p - a).dot(u);
    EXPECT_LT((p - a - along * u).norm(), 1e-6) << t;
    EXPECT_GE(along, -1e-6);
    EXPECT_LE(along, length + 1e-6);
    const Eigen::Vector3d tool = toolPose(model, move->at(t)).translation();
    const double tool_along = (tool - a).dot(u);
    EXPECT_LT((tool - a - tool_along * u).norm(), 1e-3) << t;
  }
}

TEST(LinearMove, PureRotationIsPacedLikeAJointMove) {
  const RobotModel model = defaultCellRobot();
  const Eigen::Vector3d p(0.0, 0.1, 0.1);
  const JointVector from = topDownStart(model, p);
  const double turn = kPi / 3;
  const auto move = LinearMove::plan(model, from, topDownToolPose(p, turn), MotionLimits{});
  ASSERT_TRUE(move.ok()) << move.reason;
  EXPECT_NEAR(move->duration(), Trapezoid(turn, 1.4, 1.05).duration(), 1e-9);
  EXPECT_LT(move->length(), 1e-12);
  const Eigen::Isometry3d half = move->poseAt(move->duration() / 2);
  EXPECT_NEAR(test::rotationDistance(half.linear(), topDownToolPose(p, 0.0).linear()), turn / 2,
              1e-9);
  EXPECT_LT((half.translation() - p).norm(), 1e-9);
  // Only the last wrist joint turns.
  EXPECT_NEAR(std::abs(wrapAngle(move->to()[5] - from[5])), turn, 1e-6);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(move->to()[i], from[i], 1e-6) << i;
}

// A turn of the jaws in place moves joint 6 alone and passes no singularity, however far it
// turns; the same turn with a 1 cm translation is planned.
TEST(LinearMove, QuarterTurnInPlaceIsNotASingularity) {
  const RobotModel model = defaultCellRobot();
  const Eigen::Vector3d p(0.0, 0.1, 0.1);
  const JointVector from = topDownStart(model, p);
  for (const double turn : {kPi / 2, 2.0, 3.0}) {
    const auto move = LinearMove::plan(model, from, topDownToolPose(p, turn), MotionLimits{});
    EXPECT_TRUE(move.ok()) << "turn " << turn << ": " << move.reason;
    if (move) {
      EXPECT_NEAR(move->duration(), Trapezoid(turn, 1.4, 1.05).duration(), 1e-9);
      for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(move->to()[i], from[i], 1e-6) << i;
    }
    const Eigen::Vector3d q = p + Eigen::Vector3d(0.01, 0.0, 0.0);
    EXPECT_TRUE(LinearMove::plan(model, from, topDownToolPose(q, turn), MotionLimits{}).ok())
        << turn;
  }
}

TEST(LinearMove, UnreachableLineSaysWhy) {
  const RobotModel model = defaultCellRobot();
  const JointVector from = topDownStart(model, Eigen::Vector3d(0.1, 0.0, 0.2));
  const auto move = LinearMove::plan(
      model, from, topDownToolPose(Eigen::Vector3d(2.0, 0.0, 0.2), 0.0), MotionLimits{});
  EXPECT_FALSE(move.ok());
  EXPECT_FALSE(move.reason.empty());
  EXPECT_THAT(move.reason, HasSubstr("unreachable"));
  // Without a reason to fill it still refuses.
  EXPECT_FALSE(LinearMove::plan(model, from, topDownToolPose(Eigen::Vector3d(2.0, 0.0, 0.2), 0.0),
                                MotionLimits{})
                   .ok());
}

TEST(LinearMove, LineThroughTheBaseAxisIsRefused) {
  const RobotModel model = defaultCellRobot();
  const JointVector from = topDownStart(model, Eigen::Vector3d(-0.2, -0.42, 0.2));
  const auto move = LinearMove::plan(
      model, from, topDownToolPose(Eigen::Vector3d(0.2, -0.42, 0.2), 0.0), MotionLimits{});
  EXPECT_FALSE(move.ok());
  EXPECT_FALSE(move.reason.empty());
}

}  // namespace
}  // namespace busboy
