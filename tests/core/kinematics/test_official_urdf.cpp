// The official Universal Robots description (ur_description's xacro output), whose joint origins
// are not in DH form: the loader derives the DH parameters, the base and the flange from the
// chain's geometry, and the derived model moves exactly as the URDF's own tree does. The fixtures
// in data/ are written in that form from the published UR5 and UR5e parameters; their
// package://ur_description meshes resolve to small files each test writes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../../support/text_file.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/urdf_robot.h"
#include "kinematics_test_support.h"
#include "model/cell_parameters.h"

namespace busboy {
namespace {

using busboy::test::readText;
using busboy::test::writeText;

namespace fs = std::filesystem;
using test::kPi;
using ::testing::HasSubstr;

const fs::path kData = fs::path(__FILE__).parent_path() / "data";

class OfficialUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("busboy_official_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    // The meshes the fixtures name, as a ur_description package folder in the search path.
    for (const char* arm : {"ur5", "ur5e"}) {
      for (const char* mesh :
           {"base", "shoulder", "upperarm", "forearm", "wrist1", "wrist2", "wrist3"}) {
        writeText(packageMesh(arm, mesh), "<?xml version=\"1.0\"?>\n<COLLADA/>\n");
      }
    }
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path packageMesh(const std::string& arm, const std::string& mesh) const {
    return dir_ / "ur_description" / "meshes" / arm / "visual" / (mesh + ".dae");
  }
  UrdfRobot load(const std::string& arm) const {
    return loadUrdfRobot(kData / (arm + "_official.urdf"), {dir_});
  }

  // The UR5 fixture with each `from` replaced by its `to` (each must occur exactly once), written
  // to a temporary file; loading it must throw a UrdfError naming the file and every `parts`.
  void expectRejected(const std::vector<std::pair<std::string, std::string>>& replacements,
                      const std::vector<std::string>& parts) {
    std::string text = readText(kData / "ur5_official.urdf");
    for (const auto& [from, to] : replacements) {
      const auto at = text.find(from);
      ASSERT_NE(at, std::string::npos) << "test setup: '" << from << "' is not in the fixture";
      ASSERT_EQ(text.find(from, at + 1), std::string::npos)
          << "test setup: '" << from << "' is there twice";
      text.replace(at, from.size(), to);
    }
    const fs::path file = dir_ / "robot.urdf";
    writeText(file, text);
    try {
      loadUrdfRobot(file, {dir_});
      ADD_FAILURE() << "accepted";
    } catch (const UrdfError& e) {
      EXPECT_THAT(e.what(), HasSubstr(file.string()));
      for (const std::string& p : parts) EXPECT_THAT(e.what(), HasSubstr(p));
    }
  }
  fs::path dir_;
};

void expectPublishedDh(const UrParameters& got, const UrParameters& want) {
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    EXPECT_NEAR(got.d[i], want.d[i], 1e-9) << "d" << i + 1;
    EXPECT_NEAR(got.a[i], want.a[i], 1e-9) << "a" << i + 1;
    EXPECT_NEAR(got.alpha[i], want.alpha[i], 1e-9) << "alpha" << i + 1;
  }
}

// Over 1000 random poses, the derived model's flange is the URDF tree's tool0 (and every DH
// frame's axis lies on the URDF joint's axis); returns the largest disagreement, m or rad.
double worstDisagreement(const UrdfRobot& robot, unsigned seed) {
  Rng rng(seed);
  double worst = 0.0;
  const std::vector<std::string> axis_links{"shoulder_link", "upper_arm_link", "forearm_link",
                                            "wrist_1_link",  "wrist_2_link",   "wrist_3_link"};
  for (int n = 0; n < 1000; ++n) {
    const JointVector q = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    const auto poses = linkPoses(robot, armJointValues(q));
    KinematicsData data;
    forwardKinematics(robot.model, data, q);
    const Eigen::Isometry3d& tool0 = poses.at("tool0");
    worst = std::max({worst, test::positionDistance(data.frames[kArmJoints], tool0),
                      test::rotationDistance(data.frames[kArmJoints].linear(), tool0.linear())});
    // DH frame i-1's z is joint i's axis (the URDF's fixture axes are the link frames' z).
    for (std::size_t i = 0; i < kArmJoints; ++i) {
      const Eigen::Isometry3d& link = poses.at(axis_links[i]);
      const Eigen::Vector3d z = data.frames[i].linear().col(2);
      const Eigen::Vector3d off = link.translation() - data.frames[i].translation();
      worst = std::max({worst, (z - link.linear().col(2)).norm(), (off - off.dot(z) * z).norm()});
    }
  }
  return worst;
}

TEST_F(OfficialUrdf, Ur5LoadsWithThePublishedDhParameters) {
  const UrdfRobot robot = load("ur5");
  expectPublishedDh(robot.model.parameters(), ur5Parameters());
  EXPECT_EQ(robot.root, "world");
  // The DH base is the description's "base" frame: base_link turned half a turn about z.
  const auto zero = linkPoses(robot, {});
  EXPECT_TRUE(robot.model.baseInTable().isApprox(zero.at("base"), 1e-9));
  EXPECT_TRUE(robot.model.baseInTable().isApprox(zero.at("base_link_inertia"), 1e-9));
  EXPECT_NEAR(robot.model.baseInTable().translation().norm(), 0.0, 1e-12);
  // No tcp in the official description: the cell's gripper is assumed.
  EXPECT_DOUBLE_EQ(robot.model.toolOffset(), defaultCell().tcp_offset);
  const UrParameters& p = robot.model.parameters();
  EXPECT_NEAR(p.upper[2], kPi, 1e-12);  // the elbow's +-180 degrees
  EXPECT_NEAR(p.lower[0], -2 * kPi, 1e-12);
  EXPECT_NEAR(p.max_speed[5], kPi, 1e-12);
}

TEST_F(OfficialUrdf, Ur5eLoadsWithThePublishedDhParameters) {
  const UrdfRobot robot = load("ur5e");
  expectPublishedDh(robot.model.parameters(), ur5eParameters());
  EXPECT_TRUE(robot.model.baseInTable().isApprox(linkPoses(robot, {}).at("base"), 1e-9));
}

TEST_F(OfficialUrdf, DerivedModelMovesAsTheUrdfTree) {
  for (const char* arm : {"ur5", "ur5e"}) {
    const UrdfRobot robot = load(arm);
    const double worst = worstDisagreement(robot, 17);
    EXPECT_LT(worst, 1e-9) << arm;
    RecordProperty(std::string(arm) + "_worst_disagreement", std::to_string(worst));
    std::cout << arm << ": largest FK disagreement over 1000 poses " << worst << " (m or rad)\n";
  }
}

TEST_F(OfficialUrdf, DerivedModelIsTheProjectsUr5) {
  // The same arm as the project's own DH-form description, up to where the base stands.
  const UrdfRobot robot = load("ur5");
  const RobotModel reference(ur5Parameters(), robot.model.baseInTable(), defaultCell().tcp_offset);
  Rng rng(3);
  for (int n = 0; n < 200; ++n) {
    const JointVector q = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    EXPECT_LT(test::positionDistance(toolPose(robot.model, q), toolPose(reference, q)), 1e-9);
    EXPECT_LT(
        test::rotationDistance(toolPose(robot.model, q).linear(), toolPose(reference, q).linear()),
        1e-9);
  }
}

TEST_F(OfficialUrdf, InverseKinematicsOfTheDerivedModelReachesTheUrdfsTool0) {
  const UrdfRobot robot = load("ur5");
  Rng rng(23);
  int solved = 0;
  for (int n = 0; n < 200; ++n) {
    const JointVector q = test::randomJoints(rng, -kPi, kPi);
    const Eigen::Isometry3d tool0 = linkPoses(robot, armJointValues(q)).at("tool0");
    const IkResult ik = inverseKinematics(robot.model, tool0 * robot.model.flangeToTool());
    if (!ik.reachable()) continue;  // a wrist singularity, or joint limits
    ++solved;
    for (const JointVector& s : ik.solutions) {
      const Eigen::Isometry3d reached = linkPoses(robot, armJointValues(s)).at("tool0");
      EXPECT_LT(test::positionDistance(reached, tool0), 1e-9);
      EXPECT_LT(test::rotationDistance(reached.linear(), tool0.linear()), 1e-9);
    }
  }
  EXPECT_GT(solved, 150);
}

TEST_F(OfficialUrdf, VisualsHangOnTheUrdfsOwnLinks) {
  const UrdfRobot robot = load("ur5");
  std::set<std::string> links;
  for (const LinkVisual& v : robot.visuals) {
    links.insert(v.link);
    EXPECT_EQ(v.mesh.extension(), ".dae");
    EXPECT_TRUE(fs::is_regular_file(v.mesh)) << v.mesh;
    EXPECT_EQ(v.mesh.parent_path(), packageMesh("ur5", "base").parent_path());
    if (v.link == "upper_arm_link") {
      EXPECT_TRUE(v.origin.translation().isApprox(Eigen::Vector3d(0, 0, 0.13585), 1e-12));
    }
  }
  const std::set<std::string> expected{"base_link_inertia", "shoulder_link", "upper_arm_link",
                                       "forearm_link",      "wrist_1_link",  "wrist_2_link",
                                       "wrist_3_link"};
  EXPECT_EQ(links, expected);
}

TEST_F(OfficialUrdf, PlacedOnAPedestalTheBaseFollows) {
  Eigen::Isometry3d mount = test::translation(0.3, -0.5, 0.7);
  mount.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.1, 1.0).normalized()));
  std::ostringstream xyz;
  xyz.precision(17);
  const Eigen::Vector3d rpy = mount.linear().eulerAngles(2, 1, 0);  // yaw, pitch, roll
  xyz << "<origin xyz=\"" << mount.translation().x() << " " << mount.translation().y() << " "
      << mount.translation().z() << "\" rpy=\"" << rpy[2] << " " << rpy[1] << " " << rpy[0]
      << "\"/>";
  std::string text = readText(kData / "ur5_official.urdf");
  const std::string from =
      "<parent link=\"world\"/>\n    <child link=\"base_link\"/>\n    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(),
               "<parent link=\"world\"/>\n    <child link=\"base_link\"/>\n    " + xyz.str());
  writeText(dir_ / "pedestal.urdf", text);
  const UrdfRobot robot = loadUrdfRobot(dir_ / "pedestal.urdf", {dir_});
  expectPublishedDh(robot.model.parameters(), ur5Parameters());
  const Eigen::Isometry3d half_turn(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(robot.model.baseInTable().isApprox(mount * half_turn, 1e-9));
  EXPECT_LT(worstDisagreement(robot, 29), 1e-9);
}

TEST_F(OfficialUrdf, TcpBelowTool0IsTheToolOffset) {
  expectRejected(
      {{"<link name=\"tool0\"/>",
        "<link name=\"tool0\"/>\n  <link name=\"tcp\"/>\n  <joint name=\"tool0-tcp\" type=\"fixed\"><parent link=\"tool0\"/><child link=\"tcp\"/><origin xyz=\"0.01 0 0.2\" rpy=\"0 0 0\"/></joint>"}},
      {"link 'tcp'", "z axis"});
  std::string text = readText(kData / "ur5_official.urdf");
  text.replace(
      text.find("<link name=\"tool0\"/>"), 20,
      "<link name=\"tool0\"/>\n  <link name=\"tcp\"/>\n  <joint name=\"tool0-tcp\" type=\"fixed\"><parent link=\"tool0\"/>"
      "<child link=\"tcp\"/><origin xyz=\"0 0 0.2\" rpy=\"0 0 0\"/></joint>");
  writeText(dir_ / "tcp.urdf", text);
  EXPECT_NEAR(loadUrdfRobot(dir_ / "tcp.urdf", {dir_}).model.toolOffset(), 0.2, 1e-12);
}

TEST_F(OfficialUrdf, MissingMeshPackageIsNamed) {
  try {
    loadUrdfRobot(kData / "ur5_official.urdf", {dir_ / "elsewhere"});
    ADD_FAILURE() << "accepted";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), HasSubstr("package://ur_description/meshes/ur5/visual/"));
    EXPECT_THAT(e.what(),
                HasSubstr((dir_ / "elsewhere/ur_description/meshes/ur5/visual/").string()));
  }
}

TEST_F(OfficialUrdf, UrdfInsideItsPackageFindsThePackagesMeshes) {
  // ur_description/urdf/ur5.urdf: package://ur_description/... resolves with no search path.
  const fs::path file = dir_ / "ur_description" / "urdf" / "ur5.urdf";
  writeText(file, readText(kData / "ur5_official.urdf"));
  const UrdfRobot robot = loadUrdfRobot(file, {});
  ASSERT_FALSE(robot.visuals.empty());
  for (const LinkVisual& v : robot.visuals)
    EXPECT_EQ(v.mesh.parent_path(), packageMesh("ur5", "base").parent_path());
}

TEST_F(OfficialUrdf, FiveJointArmIsRefused) {
  expectRejected({{"<joint name=\"wrist_3_joint\" type=\"revolute\">",
                   "<joint name=\"wrist_3_weld\" type=\"fixed\">"}},
                 {"joint 'wrist_3_joint' is missing", "a UR's arm joints are"});
}

TEST_F(OfficialUrdf, PrismaticJointIsRefused) {
  expectRejected({{"<joint name=\"elbow_joint\" type=\"revolute\">",
                   "<joint name=\"elbow_joint\" type=\"prismatic\">"}},
                 {"joint 'elbow_joint'", "must be revolute", "not prismatic"});
}

TEST_F(OfficialUrdf, OtherJointNamesAreRefused) {
  expectRejected({{"name=\"shoulder_pan_joint\"", "name=\"joint_1\""}},
                 {"joint 'shoulder_pan_joint' is missing"});
}

TEST_F(OfficialUrdf, ExtraMovingJointOnTheChainIsRefused) {
  expectRejected({{"<joint name=\"wrist_3-flange\" type=\"fixed\">",
                   "<joint name=\"tool_changer\" type=\"continuous\">"}},
                 {"joint 'tool_changer'", "continuous joint on the chain from 'world' to 'tool0'"});
}

TEST_F(OfficialUrdf, JointOnABranchIsRefused) {
  // The elbow hangs on the shoulder instead of the upper arm: wrist 1 follows the shoulder lift.
  expectRejected({{"<parent link=\"forearm_link\"/>", "<parent link=\"upper_arm_link\"/>"}},
                 {"joint 'elbow_joint' is not on the chain from 'world' to 'tool0'"});
}

TEST_F(OfficialUrdf, OffsetElbowIsNotAUr) {
  // The forearm 1 cm out of the arm's plane: no UR's zero pose.
  expectRejected({{"<origin xyz=\"-0.39225 0 0.10915\"", "<origin xyz=\"-0.39225 0.01 0.10915\""}},
                 {"not of the UR form", "the zero of joint 'elbow_joint'",
                  "origins of 'elbow_joint' and 'wrist_1_joint'"});
}

TEST_F(OfficialUrdf, SkewWristIsNotAUr) {
  expectRejected(
      {{"<origin xyz=\"0 -0.09465 -1.941303950897609e-11\" rpy=\"1.570796327 0 0\"/>",
        "<origin xyz=\"0.02 -0.09465 0\" rpy=\"1.570796327 0 0\"/>"}},
      {"not of the UR form", "the axes of 'wrist_1_joint' and 'wrist_2_joint' pass 0.02 m apart"});
}

TEST_F(OfficialUrdf, TiltedToolFrameIsRefused) {
  // flange-tool0 turned about the flange's z (across axis 6), then moved across axis 6.
  expectRejected({{"<origin xyz=\"0 0 0\" rpy=\"1.5707963267948966 0 1.5707963267948966\"/>",
                   "<origin xyz=\"0 0 0\" rpy=\"1.5707963267948966 0 1.7707963267948966\"/>"}},
                 {"no flange frame", "link 'tool0' has its z axis at 0.2"});
  expectRejected({{"<origin xyz=\"0 0 0\" rpy=\"1.5707963267948966 0 1.5707963267948966\"/>",
                   "<origin xyz=\"0 0.01 0\" rpy=\"1.5707963267948966 0 1.5707963267948966\"/>"}},
                 {"link 'tool0': its origin lies 0.01 m off the axis of 'wrist_3_joint'"});
}

TEST_F(OfficialUrdf, StandsInTheCellAsTheCellsArm) {
  // --urdf of the tools: a robot-only description stands where the cell's arm does, among the
  // cell's furniture, with the cell's gripper on its tool0.
  const UrdfRobot robot = loadCellRobot("ur5", kData / "ur5_official.urdf", {dir_});
  const RobotModel reference = defaultCellRobot();
  EXPECT_EQ(robot.root, "table");
  EXPECT_TRUE(robot.model.baseInTable().isApprox(reference.baseInTable(), 1e-12));
  expectPublishedDh(robot.model.parameters(), ur5Parameters());
  std::set<std::string> visual_links;
  for (const LinkVisual& v : robot.visuals) {
    visual_links.insert(v.link);
    // The arm is the description's (Collada meshes), not the cell's own (OBJ).
    if (v.link.find("_link") != std::string::npos && v.link != "camera_link") {
      EXPECT_EQ(v.mesh.extension(), ".dae") << v.link;
    }
  }
  for (const char* link : {"table", "bin", "camera_link", "gripper_base", "left_finger",
                           "base_link_inertia", "wrist_3_link"}) {
    EXPECT_TRUE(visual_links.count(link)) << link;
  }
  Rng rng(11);
  for (int n = 0; n < 200; ++n) {
    const JointVector q = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    const auto poses = linkPoses(robot, armJointValues(q));
    EXPECT_LT(test::positionDistance(poses.at("tcp"), toolPose(reference, q)), 1e-9);
    EXPECT_LT(test::rotationDistance(poses.at("tcp").linear(), toolPose(reference, q).linear()),
              1e-9);
    EXPECT_LT(test::positionDistance(poses.at("tool0"), flangePose(robot.model, q)), 1e-9);
  }
  // The project's own cell is untouched.
  EXPECT_EQ(loadCellRobot("ur5").joints.size(),
            loadUrdfRobot(cellUrdfPath("ur5"), {resourceDirectory()}).joints.size());
}

}  // namespace
}  // namespace busboy
