// The design notes' promise: from the cell's base, top-down grasps reach every point of the table,
// in the one arm configuration (the home pose's branch) every target is reached in.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "execution/cell_motion.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/urdf_robot.h"
#include "kinematics_test_support.h"
#include "model/cell_parameters.h"

namespace busboy {
namespace {

using test::kPi;
using ::testing::HasSubstr;

struct GridMiss {
  int count = 0;
  std::string first;
};

// Every point of a 1 cm grid over the table (edges included) at tool height z and jaw angle theta.
GridMiss missesOnTableGrid(const RobotModel& model, const CellMotion& motion, double z,
                           double theta) {
  const TableSize& table = defaultCell().table;
  const int nx = static_cast<int>(std::lround(table.x / 0.01));
  const int ny = static_cast<int>(std::lround(table.y / 0.01));
  GridMiss miss;
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      const double x = -table.x / 2 + table.x * i / nx;
      const double y = -table.y / 2 + table.y * j / ny;
      const Eigen::Isometry3d target = topDownToolPose(Eigen::Vector3d(x, y, z), theta);
      const IkResult ik = inverseKinematics(model, target);
      const auto q = solutionInBranch(model, ik, motion.branch(), motion.home());
      bool ok = q.has_value() && model.withinLimits(*q);
      if (ok) {
        const Eigen::Isometry3d reached = toolPose(model, *q);
        ok = test::positionDistance(reached, target) < 1e-9 &&
             test::rotationDistance(reached.linear(), target.linear()) < 1e-9;
      }
      if (!ok && miss.count++ == 0) {
        std::ostringstream os;
        os << "(" << x << ", " << y << ", " << z << ") theta " << theta << ": "
           << (ik.reason.empty() ? "not in the home branch" : ik.reason);
        miss.first = os.str();
      }
    }
  }
  return miss;
}

class TableReach : public ::testing::TestWithParam<double> {};

TEST_P(TableReach, EveryGridPointTopDownInTheHomeBranch) {
  const RobotModel model = defaultCellRobot();
  const CellMotion motion(defaultCellRobot(), defaultCell());
  const double z = GetParam();
  for (const double theta : {0.0, kPi / 2, 2.5}) {
    const GridMiss miss = missesOnTableGrid(model, motion, z, theta);
    EXPECT_EQ(miss.count, 0) << "first miss: " << miss.first;
  }
}

// Grasp heights (utensil 0.015, bowl 0.045, cup 0.075, the highest stack 0.115), the approach
// heights 0.10 above them, and the table itself.
INSTANTIATE_TEST_SUITE_P(GraspAndApproachHeights, TableReach,
                         ::testing::Values(0.0, 0.015, 0.045, 0.075, 0.115, 0.145, 0.175, 0.2,
                                           0.215));

// The alternative arm: the UR5e of its cell URDF (base at y = -0.44 for its longer d4).
TEST(Reach, Ur5eCellReachesTheWholeTableToo) {
  const RobotModel model = loadUrdfRobot(cellUrdfPath("ur5e"), {resourceDirectory()}).model;
  const CellMotion motion(model, defaultCell());
  for (const double z : {0.015, 0.115, 0.215}) {
    const GridMiss miss = missesOnTableGrid(model, motion, z, 0.0);
    EXPECT_EQ(miss.count, 0) << "first miss: " << miss.first;
  }
}

TEST(Reach, HomeIsTheBinDropPoseElbowUp) {
  const RobotModel model = defaultCellRobot();
  const CellMotion motion(defaultCellRobot(), defaultCell());
  const Eigen::Isometry3d drop = motion.binDropPose();
  const Eigen::Isometry3d expected = topDownToolPose(Eigen::Vector3d(0.60, -0.20, 0.35), 0.0);
  EXPECT_LT(test::positionDistance(drop, expected), 1e-12);
  EXPECT_LT(test::rotationDistance(drop.linear(), expected.linear()), 1e-12);
  EXPECT_GT(drop.translation().z(), defaultCell().bin.rim_z);

  const IkResult ik = inverseKinematics(model, drop);
  ASSERT_TRUE(ik.reachable()) << ik.reason;
  const Eigen::Isometry3d home = toolPose(model, motion.home());
  EXPECT_LT(test::positionDistance(home, drop), 1e-9);
  EXPECT_LT(test::rotationDistance(home.linear(), drop.linear()), 1e-9);
  EXPECT_TRUE(model.withinLimits(motion.home()));
  const auto branch = branchOf(model, motion.home());
  ASSERT_TRUE(branch.has_value());
  EXPECT_EQ(*branch, motion.branch());

  // Elbow up: no other solution of the drop pose holds the elbow higher, and the elbow is above
  // the shoulder.
  KinematicsData home_frames;
  forwardKinematics(model, home_frames, motion.home());
  const double elbow_z = home_frames.frames[2].translation().z();
  EXPECT_GT(elbow_z, home_frames.frames[1].translation().z());
  for (const JointVector& s : ik.solutions) {
    KinematicsData data;
    forwardKinematics(model, data, s);
    EXPECT_LE(data.frames[2].translation().z(), elbow_z + 1e-12);
  }
}

// The drop pose and a few centimetres around it (the bin's far corners, 0.77 m out at 0.35 m
// height, are beyond the arm's reach; the arm only ever releases at the centre).
TEST(Reach, AroundTheBinDropPoseIsReachable) {
  const RobotModel model = defaultCellRobot();
  const CellMotion motion(defaultCellRobot(), defaultCell());
  const BinGeometry& bin = defaultCell().bin;
  for (const double dx : {-0.05, 0.0, 0.05}) {
    for (const double dy : {-0.05, 0.0, 0.05}) {
      const Eigen::Isometry3d pose =
          topDownToolPose(Eigen::Vector3d(bin.centre.x + dx, bin.centre.y + dy, 0.35), 0.0);
      const IkResult ik = inverseKinematics(model, pose);
      EXPECT_TRUE(solutionInBranch(model, ik, motion.branch(), motion.home()).has_value())
          << dx << ", " << dy << ": " << ik.reason;
    }
  }
}

TEST(Reach, FarAwayIsUnreachable) {
  const RobotModel model = defaultCellRobot();
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(2.0, 0.0, 0.1), Eigen::Vector3d(0.0, 1.6, 0.0),
                                   Eigen::Vector3d(0.0, -0.42, 1.5)}) {
    const IkResult ik = inverseKinematics(model, topDownToolPose(p, 0.0));
    EXPECT_FALSE(ik.reachable()) << p.transpose();
    EXPECT_TRUE(ik.solutions.empty());
    EXPECT_FALSE(ik.reason.empty());
    EXPECT_THAT(ik.reason, HasSubstr("unreachable"));
  }
}

TEST(Reach, WithinD4OfTheBaseAxisIsUnreachableTopDown) {
  const RobotModel model = defaultCellRobot();
  // Right above the base, and 5 cm off its axis: the wrist would have to be within d4 = 0.109.
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.0, -0.42, 0.2), Eigen::Vector3d(0.05, -0.42, 0.1),
        Eigen::Vector3d(0.0, -0.33, 0.05)}) {
    const IkResult ik = inverseKinematics(model, topDownToolPose(p, 0.3));
    EXPECT_FALSE(ik.reachable()) << p.transpose();
    EXPECT_THAT(ik.reason, HasSubstr("unreachable"));
    EXPECT_THAT(ik.reason, HasSubstr("base axis"));
  }
}

TEST(Reach, NearTableEdgeNeedsTheBaseTwoCentimetresBack) {
  // The design notes' base at (0, -0.40) leaves the table edge right in front of it within
  // d4 = 0.109 of the base axis; the cell's base at (0, -0.42) reaches it.
  const Eigen::Isometry3d edge = topDownToolPose(Eigen::Vector3d(0.0, -0.305, 0.015), 0.0);
  const RobotModel notes(ur5Parameters(), test::translation(0, -0.40, 0), 0.16);
  const IkResult from_notes = inverseKinematics(notes, edge);
  EXPECT_FALSE(from_notes.reachable());
  EXPECT_THAT(from_notes.reason, HasSubstr("base axis"));
  EXPECT_TRUE(inverseKinematics(defaultCellRobot(), edge).reachable());
}

}  // namespace
}  // namespace busboy
