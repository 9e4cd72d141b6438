// Closed-form inverse kinematics: round trips over seeded random joint vectors, branches, turn
// variants and the choice of the nearest solution.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "kinematics/inverse_kinematics.h"
#include "kinematics_test_support.h"

namespace busboy {
namespace {

using test::jointDistance;
using test::jointDistanceModTurn;
using test::kPi;
using ::testing::HasSubstr;

std::string show(const JointVector& q) {
  std::ostringstream os;
  test::printJoints(os, q);
  return os.str();
}

TEST(InverseKinematics, RoundTripOverRandomJointVectors) {
  const RobotModel model = defaultCellRobot();
  Rng rng(2024);
  int checked = 0;
  double worst_position = 0.0;
  double worst_rotation = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const JointVector q = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    const Eigen::Isometry3d target = toolPose(model, q);
    const IkResult ik = inverseKinematics(model, target);
    ASSERT_TRUE(ik.reachable()) << show(q) << ": " << ik.reason;
    EXPECT_TRUE(ik.reason.empty()) << ik.reason;
    EXPECT_LE(ik.solutions.size(), 8u);
    ASSERT_EQ(ik.branches.size(), ik.solutions.size());
    bool found = false;
    for (std::size_t i = 0; i < ik.solutions.size(); ++i) {
      const JointVector& s = ik.solutions[i];
      const Eigen::Isometry3d pose = toolPose(model, s);
      const double dp = test::positionDistance(pose, target);
      const double dr = test::rotationDistance(pose.linear(), target.linear());
      worst_position = std::max(worst_position, dp);
      worst_rotation = std::max(worst_rotation, dr);
      EXPECT_LT(dp, 1e-9) << "q " << show(q) << " solution " << show(s);
      EXPECT_LT(dr, 1e-9) << "q " << show(q) << " solution " << show(s);
      EXPECT_TRUE(model.withinLimits(s)) << show(s);
      for (const double v : s) EXPECT_TRUE(v > -kPi - 1e-12 && v <= kPi + 1e-12) << show(s);
      found = found || jointDistanceModTurn(s, q) < 1e-7;
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_FALSE(ik.branches[i] == ik.branches[j]) << "branch repeated for " << show(q);
        EXPECT_GT(jointDistanceModTurn(ik.solutions[i], ik.solutions[j]), 1e-9);
      }
    }
    EXPECT_TRUE(found) << "the original " << show(q) << " is not among the solutions";
    ++checked;
  }
  EXPECT_EQ(checked, 2000);
  std::ostringstream worst;
  worst << worst_position << " m, " << worst_rotation << " rad";
  RecordProperty("worst_round_trip_error", worst.str());
}

TEST(InverseKinematics, GenericPoseHasAllEightBranches) {
  const RobotModel model = defaultCellRobot();
  const IkResult ik =
      inverseKinematics(model, toolPose(model, JointVector{0.4, -1.2, 1.3, -1.6, -1.4, 0.5}));
  ASSERT_EQ(ik.solutions.size(), 8u);
  std::set<std::tuple<int, int, int>> seen;
  for (const IkBranch& b : ik.branches) {
    EXPECT_TRUE(std::abs(b.shoulder) == 1 && std::abs(b.wrist) == 1 && std::abs(b.elbow) == 1);
    seen.insert({b.shoulder, b.wrist, b.elbow});
  }
  EXPECT_EQ(seen.size(), 8u);
}

// At the singularities (wrist: q5 = 0 or pi; elbow: q3 = 0 or pi; the stretched zero pose) the
// solutions are fewer or coincide, but each still reproduces the pose to the documented check.
TEST(InverseKinematics, SingularConfigurationsStillReproduceThePose) {
  const RobotModel model = defaultCellRobot();
  for (const JointVector& q :
       {JointVector{0.4, -1.2, 1.3, -1.6, 0.0, 0.5}, JointVector{0.4, -1.2, 1.3, -1.6, kPi, 0.5},
        JointVector{0.4, -1.2, 0.0, -1.6, -1.4, 0.5}, JointVector{0.4, -1.2, kPi, -1.6, -1.4, 0.5},
        JointVector{0, -kPi / 2, 0, -kPi / 2, 0, 0}, JointVector{}}) {
    const Eigen::Isometry3d target = toolPose(model, q);
    const IkResult ik = inverseKinematics(model, target);
    ASSERT_TRUE(ik.reachable()) << show(q) << ": " << ik.reason;
    EXPECT_LE(ik.solutions.size(), 8u);
    EXPECT_EQ(ik.branches.size(), ik.solutions.size());
    for (const JointVector& s : ik.solutions) {
      const Eigen::Isometry3d pose = toolPose(model, s);
      EXPECT_LT(test::positionDistance(pose, target), 1e-7) << show(q) << " -> " << show(s);
      EXPECT_LT(test::rotationDistance(pose.linear(), target.linear()), 1e-7)
          << show(q) << " -> " << show(s);
    }
  }
  // With q5 = 0 joints 4 and 6 turn about one axis: theta6 = 0 is kept, so a q6 != 0 is not
  // among the solutions and no branch holds it; the sum q2 + q3 + q4 + q6 is kept.
  const JointVector wrist_singular{0.4, -1.2, 1.3, -1.6, 0.0, 0.5};
  EXPECT_FALSE(branchOf(model, wrist_singular).has_value());
  const IkResult ik = inverseKinematics(model, toolPose(model, wrist_singular));
  int singular = 0;
  for (const JointVector& s : ik.solutions) {
    if (std::abs(std::sin(s[4])) > 1e-12) continue;  // the other shoulder is not singular
    ++singular;
    EXPECT_DOUBLE_EQ(s[5], 0.0) << show(s);
    EXPECT_NEAR(wrapAngle(s[1] + s[2] + s[3] + s[5]), wrapAngle(-1.2 + 1.3 - 1.6 + 0.5), 1e-6)
        << show(s);
  }
  EXPECT_GT(singular, 0);
}

TEST(InverseKinematics, NearestSolutionOfItsOwnPoseIsTheStart) {
  const RobotModel model = defaultCellRobot();
  Rng rng(7);
  for (int n = 0; n < 300; ++n) {
    const JointVector q = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    const IkResult ik = inverseKinematics(model, toolPose(model, q));
    const auto nearest = nearestSolution(model, ik, q);
    ASSERT_TRUE(nearest.has_value()) << show(q);
    EXPECT_LT(jointDistance(*nearest, q), 1e-7) << show(q) << " -> " << show(*nearest);
  }
}

TEST(InverseKinematics, NearestSolutionMinimisesTheLeadingAxis) {
  const RobotModel model = defaultCellRobot();
  const JointVector q{0.4, -1.2, 1.3, -1.6, -1.4, 0.5};
  const IkResult ik = inverseKinematics(model, toolPose(model, q));
  JointVector current = q;
  current[1] += 0.2;  // not a solution, nearest to q
  current[3] -= 0.1;
  const auto nearest = nearestSolution(model, ik, current);
  ASSERT_TRUE(nearest.has_value());
  EXPECT_LT(jointDistance(*nearest, q), 1e-7);
  // Starting one turn away on joint 6, the nearest is the turned variant of q.
  current = q;
  current[5] = q[5] - 2 * kPi;
  const auto turned = nearestSolution(model, ik, current);
  ASSERT_TRUE(turned.has_value());
  EXPECT_NEAR((*turned)[5], q[5] - 2 * kPi, 1e-7);
  // No solutions: nullopt.
  EXPECT_FALSE(nearestSolution(model, IkResult{}, q).has_value());
}

TEST(InverseKinematics, TurnVariantsStayWithinTheLimits) {
  const RobotModel model = defaultCellRobot();
  const JointVector q{0.5, -0.5, 3.5, -3.5, 0.0, 6.0};
  const std::vector<JointVector> variants = turnVariants(model, q);
  // Per joint: 0.5 -> {0.5, 0.5 - 2pi}; -0.5 -> {-0.5, -0.5 + 2pi}; 3.5 -> {3.5, 3.5 - 2pi};
  // -3.5 -> {-3.5, -3.5 + 2pi}; 0 -> {0, -2pi, 2pi} (the limits are inclusive); 6 -> {6, 6 - 2pi}.
  EXPECT_EQ(variants.size(), 2u * 2u * 2u * 2u * 3u * 2u);
  std::set<JointVector> distinct(variants.begin(), variants.end());
  EXPECT_EQ(distinct.size(), variants.size());
  EXPECT_TRUE(distinct.count(q));
  for (const JointVector& v : variants) {
    EXPECT_TRUE(model.withinLimits(v)) << show(v);
    EXPECT_LT(jointDistanceModTurn(v, q), 1e-12) << show(v);
  }
  JointVector minus = q;
  minus[0] = 0.5 - 2 * kPi;
  EXPECT_TRUE(distinct.count(minus));
  JointVector plus = q;
  plus[0] = 0.5 + 2 * kPi;
  EXPECT_FALSE(distinct.count(plus));
}

TEST(InverseKinematics, TurnVariantsOfAJointAtHalfARadian) {
  const RobotModel model = defaultCellRobot();
  const JointVector q{0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
  const std::vector<JointVector> variants = turnVariants(model, q);
  EXPECT_EQ(variants.size(), 64u);
  for (const JointVector& v : variants) {
    for (const double x : v) EXPECT_TRUE(x == 0.5 || x == 0.5 - 2 * kPi) << x;
  }
}

TEST(InverseKinematics, BranchOfAndSolutionInBranchAgree) {
  const RobotModel model = defaultCellRobot();
  Rng rng(99);
  for (int n = 0; n < 300; ++n) {
    const JointVector q = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    const IkResult ik = inverseKinematics(model, toolPose(model, q));
    const auto branch = branchOf(model, q);
    ASSERT_TRUE(branch.has_value()) << show(q);
    // The branch of q is the one whose solution equals q modulo a turn.
    const auto index =
        std::find(ik.branches.begin(), ik.branches.end(), *branch) - ik.branches.begin();
    ASSERT_LT(static_cast<std::size_t>(index), ik.solutions.size());
    EXPECT_LT(jointDistanceModTurn(ik.solutions[static_cast<std::size_t>(index)], q), 1e-6)
        << show(q);
    const auto in_branch = solutionInBranch(model, ik, *branch, q);
    ASSERT_TRUE(in_branch.has_value());
    EXPECT_LT(jointDistance(*in_branch, q), 1e-7) << show(q) << " -> " << show(*in_branch);
    for (std::size_t i = 0; i < ik.solutions.size(); ++i) {
      const auto b = branchOf(model, ik.solutions[i]);
      ASSERT_TRUE(b.has_value()) << show(ik.solutions[i]);
      EXPECT_EQ(*b, ik.branches[i]) << show(ik.solutions[i]);
      const auto s = solutionInBranch(model, ik, ik.branches[i], ik.solutions[i]);
      ASSERT_TRUE(s.has_value());
      EXPECT_LT(jointDistance(*s, ik.solutions[i]), 1e-12);
    }
  }
}

TEST(InverseKinematics, SolutionInBranchPicksTheTurnNearestCurrent) {
  const RobotModel model = defaultCellRobot();
  const JointVector q{0.4, -1.2, 1.3, -1.6, -1.4, 0.5};
  const IkResult ik = inverseKinematics(model, toolPose(model, q));
  const auto branch = branchOf(model, q);
  ASSERT_TRUE(branch.has_value());
  JointVector current = q;
  current[0] = q[0] - 2 * kPi + 0.1;
  current[5] = q[5] - 2 * kPi;
  const auto s = solutionInBranch(model, ik, *branch, current);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR((*s)[0], q[0] - 2 * kPi, 1e-7);
  EXPECT_NEAR((*s)[5], q[5] - 2 * kPi, 1e-7);
  EXPECT_NEAR((*s)[1], q[1], 1e-7);
  // A branch that has no solution: nullopt.
  IkResult only_one = ik;
  only_one.solutions.resize(1);
  only_one.branches.resize(1);
  const IkBranch other{-only_one.branches[0].shoulder, only_one.branches[0].wrist,
                       only_one.branches[0].elbow};
  EXPECT_FALSE(solutionInBranch(model, only_one, other, q).has_value());
}

// Solving one branch alone gives what the full solve gives for that branch, for every branch of
// random poses, reachable or not.
TEST(InverseKinematics, SolveInBranchIsTheFullSolvesSolutionOfThatBranch) {
  const RobotModel model = defaultCellRobot();
  Rng rng(5);
  int compared = 0;
  int unreachable = 0;
  for (int n = 0; n < 1000; ++n) {
    const JointVector q = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    Eigen::Isometry3d target = toolPose(model, q);
    // Every fourth pose moved out of reach, or into the base's axis, now and then.
    if (n % 4 == 3) target.translation() *= rng.uniform(0.0, 4.0);
    const IkResult ik = inverseKinematics(model, target);
    const JointVector current = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    for (const int shoulder : {1, -1}) {
      for (const int wrist : {1, -1}) {
        for (const int elbow : {1, -1}) {
          const IkBranch branch{shoulder, wrist, elbow};
          const auto full = solutionInBranch(model, ik, branch, current);
          const auto alone = solveInBranch(model, target, branch, current);
          if (!full) {
            // (At a singularity the branch could exist alone, listed under an earlier one in the
            // full solve; random poses are never exactly singular.)
            EXPECT_FALSE(alone.has_value()) << show(q);
            ++unreachable;
            continue;
          }
          ASSERT_TRUE(alone.has_value()) << show(q);
          EXPECT_LT(jointDistance(*alone, *full), 1e-12) << show(*alone) << " vs " << show(*full);
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 4000);
  EXPECT_GT(unreachable, 500);
}

TEST(InverseKinematics, MovesAJointOneTurnWhenThatIsTheOnlyWayIntoItsLimits) {
  UrParameters p = ur5Parameters();
  p.lower[0] = 0.0;  // joint 1 only in [0, 2 pi]
  const RobotModel model(p, test::translation(0, -0.42, 0), 0.16);
  const JointVector q{-1.0 + 2 * kPi, -1.2, 1.3, -1.6, -1.4, 0.5};
  const IkResult ik = inverseKinematics(model, toolPose(model, q));
  ASSERT_TRUE(ik.reachable()) << ik.reason;
  bool found = false;
  for (const JointVector& s : ik.solutions) {
    EXPECT_GE(s[0], 0.0);
    EXPECT_TRUE(model.withinLimits(s));
    found = found || jointDistance(s, q) < 1e-7;
  }
  EXPECT_TRUE(found);
}

TEST(InverseKinematics, EverySolutionBreakingALimitIsReported) {
  UrParameters p = ur5Parameters();
  p.lower[1] = 0.5;  // shoulder lift only in [0.5, 0.6]
  p.upper[1] = 0.6;
  const RobotModel model(p, Eigen::Isometry3d::Identity(), 0.16);
  const IkResult ik = inverseKinematics(
      model, toolPose(test::ur5AtOrigin(), JointVector{0.4, -1.2, 1.3, -1.6, -1.4, 0.5}));
  EXPECT_FALSE(ik.reachable());
  EXPECT_TRUE(ik.branches.empty());
  EXPECT_THAT(ik.reason, HasSubstr("unreachable"));
  EXPECT_THAT(ik.reason, HasSubstr("joint limit"));
}

TEST(InverseKinematics, UnreachablePosesSayWhy) {
  const RobotModel model = defaultCellRobot();
  const IkResult far =
      inverseKinematics(model, topDownToolPose(Eigen::Vector3d(2.0, 0.0, 0.1), 0.0));
  EXPECT_FALSE(far.reachable());
  EXPECT_THAT(far.reason, HasSubstr("unreachable"));
  EXPECT_THAT(far.reason, HasSubstr("reach"));
  const IkResult axis =
      inverseKinematics(model, topDownToolPose(Eigen::Vector3d(0.0, -0.42, 0.3), 0.0));
  EXPECT_FALSE(axis.reachable());
  EXPECT_THAT(axis.reason, HasSubstr("unreachable"));
  EXPECT_THAT(axis.reason, HasSubstr("base axis"));
}

}  // namespace
}  // namespace busboy
