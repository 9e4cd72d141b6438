// Forward kinematics of the UR5 against poses derived by hand from the DH table
// (T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kinematics/robot_model.h"
#include "kinematics_test_support.h"
#include "model/cell_parameters.h"

namespace busboy {
namespace {

using test::kPi;
using test::matrixFromColumns;
using test::ur5AtOrigin;

constexpr double kTight = 1e-12;

// UR5 DH, written out once more so the tests do not trust ur5Parameters() blindly.
constexpr double d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823;

void expectPosition(const Eigen::Isometry3d& pose, double x, double y, double z,
                    double tol = kTight) {
  EXPECT_NEAR(pose.translation().x(), x, tol);
  EXPECT_NEAR(pose.translation().y(), y, tol);
  EXPECT_NEAR(pose.translation().z(), z, tol);
}

void expectRotation(const Eigen::Isometry3d& pose, const Eigen::Matrix3d& expected) {
  EXPECT_TRUE(pose.linear().isApprox(expected, 1e-12)) << "got\n"
                                                       << pose.linear() << "\nwant\n"
                                                       << expected;
  EXPECT_LT((pose.linear() - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(UrParameters, Ur5MatchesTheDesignNotes) {
  const UrParameters p = ur5Parameters();
  EXPECT_EQ(p.name, "ur5");
  const JointVector d{d1, 0, 0, d4, d5, d6};
  const JointVector a{0, a2, a3, 0, 0, 0};
  const JointVector alpha{kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    EXPECT_DOUBLE_EQ(p.d[i], d[i]) << i;
    EXPECT_DOUBLE_EQ(p.a[i], a[i]) << i;
    EXPECT_DOUBLE_EQ(p.alpha[i], alpha[i]) << i;
    EXPECT_DOUBLE_EQ(p.lower[i], -2 * kPi) << i;
    EXPECT_DOUBLE_EQ(p.upper[i], 2 * kPi) << i;
    EXPECT_DOUBLE_EQ(p.max_speed[i], kPi) << i;
  }
}

TEST(UrParameters, Ur5eMatchesTheDesignNotes) {
  const UrParameters p = ur5eParameters();
  EXPECT_EQ(p.name, "ur5e");
  const JointVector d{0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
  const JointVector a{0, -0.425, -0.3922, 0, 0, 0};
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    EXPECT_DOUBLE_EQ(p.d[i], d[i]) << i;
    EXPECT_DOUBLE_EQ(p.a[i], a[i]) << i;
    EXPECT_DOUBLE_EQ(p.alpha[i], ur5Parameters().alpha[i]) << i;
  }
}

TEST(DhTransform, IsRzTzTxRx) {
  // Rz(pi/2) Tz(1) Tx(2) Rx(pi/2): origin at (a cos theta, a sin theta, d); x_new = y, y_new = z,
  // z_new = x.
  const Eigen::Isometry3d t = dhTransform(kPi / 2, 1.0, 2.0, kPi / 2);
  expectPosition(t, 0.0, 2.0, 1.0);
  expectRotation(t, matrixFromColumns({0, 1, 0}, {0, 0, 1}, {1, 0, 0}));
  const Eigen::Isometry3d identity = dhTransform(0.0, 0.0, 0.0, 0.0);
  EXPECT_TRUE(identity.isApprox(Eigen::Isometry3d::Identity(), 1e-15));
}

TEST(ForwardKinematics, ZeroPoseFlange) {
  // q = 0: every Rz is the identity, so the flange is Tz(d1) Rx(pi/2) Tx(a2) Tx(a3) Tz(d4) Rx(pi/2)
  // Tz(d5) Rx(-pi/2) Tz(d6): the arm lies along -x, d4 and d6 point along -y, d5 down;
  // the flange's axes are Rx(pi/2): x = (1, 0, 0), y = (0, 0, 1), z = (0, -1, 0).
  const Eigen::Isometry3d flange = flangePose(ur5AtOrigin(), JointVector{});
  expectPosition(flange, a2 + a3, -(d4 + d6), d1 - d5);
  expectPosition(flange, -0.81725, -0.19145, -0.005491);
  expectRotation(flange, matrixFromColumns({1, 0, 0}, {0, 0, 1}, {0, -1, 0}));
}

TEST(ForwardKinematics, ZeroPoseIntermediateFrames) {
  KinematicsData data;
  forwardKinematics(ur5AtOrigin(), data, JointVector{});
  expectPosition(data.frames[0], 0, 0, 0);
  expectPosition(data.frames[1], 0, 0, d1);                    // shoulder
  expectPosition(data.frames[2], a2, 0, d1);                   // elbow
  expectPosition(data.frames[3], a2 + a3, 0, d1);              // wrist 1
  expectPosition(data.frames[4], a2 + a3, -d4, d1);            // wrist 2
  expectPosition(data.frames[5], a2 + a3, -d4, d1 - d5);       // wrist 3
  expectPosition(data.frames[6], a2 + a3, -d4 - d6, d1 - d5);  // flange
  // Rx(pi/2), then Rx(pi) after joint 4, Rx(pi/2) again after joint 5.
  expectRotation(data.frames[1], matrixFromColumns({1, 0, 0}, {0, 0, 1}, {0, -1, 0}));
  expectRotation(data.frames[4], matrixFromColumns({1, 0, 0}, {0, -1, 0}, {0, 0, -1}));
  expectRotation(data.frames[5], matrixFromColumns({1, 0, 0}, {0, 0, 1}, {0, -1, 0}));
}

TEST(ForwardKinematics, ArmPointingStraightUp) {
  // q = (0, -pi/2, 0, -pi/2, 0, 0): joint 2 turns x_2 to point down, so a2 < 0 lifts the elbow
  // 0.425 above the shoulder and a3 the wrist 0.39225 above that; joint 4 turns x_4 to -x, and
  // the wrist ends d5 higher, with d4 and d6 along -y. Flange axes: x = -x, y = -z, z = -y.
  KinematicsData data;
  forwardKinematics(ur5AtOrigin(), data, JointVector{0, -kPi / 2, 0, -kPi / 2, 0, 0});
  expectPosition(data.frames[2], 0, 0, d1 - a2);
  expectPosition(data.frames[3], 0, 0, d1 - a2 - a3);
  expectPosition(data.frames[6], 0, -(d4 + d6), d1 - a2 - a3 + d5);
  expectPosition(data.frames[6], 0, -0.19145, 1.001059);
  expectRotation(data.frames[6], matrixFromColumns({-1, 0, 0}, {0, 0, -1}, {0, -1, 0}));
}

TEST(ForwardKinematics, WristTwoQuarterTurnPointsTheFlangeAlongMinusX) {
  // q = (0, 0, 0, 0, pi/2, 0): as the zero pose up to joint 4; Rz(pi/2) in frame 4 then
  // Rx(-pi/2) leave z_5 = -x, so d6 moves the flange along -x. Axes: x = -y, y = z, z = -x.
  const RobotModel model = ur5AtOrigin();
  const JointVector q{0, 0, 0, 0, kPi / 2, 0};
  const Eigen::Isometry3d flange = flangePose(model, q);
  expectPosition(flange, a2 + a3 - d6, -d4, d1 - d5);
  expectRotation(flange, matrixFromColumns({0, -1, 0}, {0, 0, 1}, {-1, 0, 0}));
  expectPosition(toolPose(model, q), a2 + a3 - d6 - 0.16, -d4, d1 - d5);
}

TEST(ForwardKinematics, ShoulderPanRotatesTheZeroPoseAboutZ) {
  const RobotModel model = ur5AtOrigin();
  KinematicsData zero;
  KinematicsData turned;
  forwardKinematics(model, zero, JointVector{});
  forwardKinematics(model, turned, JointVector{kPi / 2, 0, 0, 0, 0, 0});
  expectPosition(turned.frames[6], d4 + d6, a2 + a3, d1 - d5);
  expectPosition(turned.frames[6], 0.19145, -0.81725, -0.005491);
  // Rz(pi/2) Rx(pi/2): x = (0, 1, 0), y = (0, 0, 1), z = (1, 0, 0).
  expectRotation(turned.frames[6], matrixFromColumns({0, 1, 0}, {0, 0, 1}, {1, 0, 0}));
  const Eigen::Isometry3d rz(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(turned.frames[0].isApprox(Eigen::Isometry3d::Identity(), 1e-15));  // the base stays
  for (std::size_t i = 1; i <= kArmJoints; ++i) {
    EXPECT_TRUE((rz * zero.frames[i]).isApprox(turned.frames[i], 1e-12)) << "frame " << i;
  }
}

TEST(ForwardKinematics, WristThreeSpinsTheFlangeAboutItsOwnAxis) {
  const RobotModel model = ur5AtOrigin();
  const JointVector q{0.3, -1.1, 1.4, -0.7, 0.9, 0.0};
  JointVector spun = q;
  spun[5] = 0.8;
  const Eigen::Isometry3d a = flangePose(model, q);
  const Eigen::Isometry3d b = flangePose(model, spun);
  EXPECT_LT(test::positionDistance(a, b), kTight);
  const Eigen::Matrix3d expected =
      a.linear() * Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT(test::rotationDistance(b.linear(), expected), 1e-12);
}

TEST(ForwardKinematics, ToolIsOffsetAlongFlangeZ) {
  const RobotModel model = ur5AtOrigin();
  expectPosition(toolPose(model, JointVector{}), a2 + a3, -(d4 + d6 + 0.16), d1 - d5);
  EXPECT_DOUBLE_EQ(model.toolOffset(), 0.16);
  Rng rng(11);
  for (int n = 0; n < 100; ++n) {
    const JointVector q = test::randomJoints(rng, -kPi, kPi);
    const Eigen::Isometry3d flange = flangePose(model, q);
    const Eigen::Isometry3d tool = toolPose(model, q);
    const Eigen::Vector3d expected = flange.translation() + 0.16 * flange.linear().col(2);
    EXPECT_LT((tool.translation() - expected).norm(), kTight);
    EXPECT_LT(test::rotationDistance(tool.linear(), flange.linear()), 1e-12);
  }
}

TEST(ForwardKinematics, DefaultCellRobotStandsAtTheCellBase) {
  const RobotModel cell = defaultCellRobot();
  const RobotModel origin = ur5AtOrigin();
  EXPECT_LT((cell.baseInTable().translation() - Eigen::Vector3d(0, -0.42, 0)).norm(), kTight);
  EXPECT_TRUE(cell.baseInTable().linear().isIdentity(kTight));
  EXPECT_DOUBLE_EQ(cell.toolOffset(), 0.16);
  EXPECT_EQ(cell.parameters().name, "ur5");
  expectPosition(flangePose(cell, JointVector{}), -0.81725, -0.42 - 0.19145, -0.005491);
  Rng rng(12);
  const Eigen::Isometry3d shift = test::translation(0, -0.42, 0);
  for (int n = 0; n < 100; ++n) {
    const JointVector q = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    KinematicsData a;
    KinematicsData b;
    forwardKinematics(cell, a, q);
    forwardKinematics(origin, b, q);
    for (std::size_t i = 0; i <= kArmJoints; ++i) {
      EXPECT_TRUE(a.frames[i].isApprox(shift * b.frames[i], 1e-12)) << "frame " << i;
    }
    EXPECT_TRUE(a.tool.isApprox(shift * b.tool, 1e-12));
  }
}

TEST(ForwardKinematics, FillsEveryFrameOfTheWorkspace) {
  const RobotModel model = defaultCellRobot();
  const UrParameters& p = model.parameters();
  Rng rng(13);
  for (int n = 0; n < 50; ++n) {
    const JointVector q = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    KinematicsData data;
    for (auto& f : data.frames) f = test::translation(99, 99, 99);  // stale content
    data.tool = test::translation(99, 99, 99);
    forwardKinematics(model, data, q);
    EXPECT_TRUE(data.frames[0].isApprox(model.baseInTable(), 1e-15));
    for (std::size_t i = 0; i < kArmJoints; ++i) {
      const Eigen::Isometry3d expected =
          data.frames[i] * dhTransform(q[i], p.d[i], p.a[i], p.alpha[i]);
      EXPECT_TRUE(data.frames[i + 1].isApprox(expected, 1e-12)) << "frame " << i + 1;
      const Eigen::Matrix3d r = data.frames[i + 1].linear();
      EXPECT_TRUE((r.transpose() * r).isIdentity(1e-12));
      EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    }
    EXPECT_TRUE(data.frames[kArmJoints].isApprox(flangePose(model, q), 1e-15));
    EXPECT_TRUE(data.tool.isApprox(toolPose(model, q), 1e-15));
  }
}

TEST(TopDownToolPose, PointsDownWithJawsAlongTheta) {
  for (const double theta : {0.0, 0.7, kPi / 2, 2.5}) {
    const Eigen::Isometry3d pose = topDownToolPose(Eigen::Vector3d(0.1, -0.2, 0.05), theta);
    expectPosition(pose, 0.1, -0.2, 0.05);
    EXPECT_LT((pose.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), kTight);
    EXPECT_LT((pose.linear().col(0) - Eigen::Vector3d(std::cos(theta), std::sin(theta), 0)).norm(),
              kTight);
    EXPECT_NEAR(pose.linear().determinant(), 1.0, kTight);
    EXPECT_TRUE((pose.linear().transpose() * pose.linear()).isIdentity(kTight));
  }
}

TEST(RobotModel, WithinLimits) {
  const RobotModel model = defaultCellRobot();
  EXPECT_TRUE(model.withinLimits(JointVector{}));
  EXPECT_TRUE(model.withinLimits(JointVector{2 * kPi, -2 * kPi, 0, 0, 0, 0}));
  EXPECT_FALSE(model.withinLimits(JointVector{0, 0, 2 * kPi + 1e-9, 0, 0, 0}));
  EXPECT_FALSE(model.withinLimits(JointVector{0, 0, 0, 0, 0, -7.0}));
  EXPECT_FALSE(
      model.withinLimits(JointVector{0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 0}));
}

}  // namespace
}  // namespace busboy
