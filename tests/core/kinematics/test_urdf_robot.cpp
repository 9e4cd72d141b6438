// Loading the cell's robot from its URDF: the DH parameters read back from the joint origins,
// the base from the fixed joints above it, every mesh resolved; and every malformed input
// rejected with a message naming the file and the element.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../../support/text_file.h"
#include "kinematics/urdf_robot.h"
#include "kinematics_test_support.h"

namespace busboy {
namespace {

using busboy::test::readText;
using busboy::test::writeText;

namespace fs = std::filesystem;
using test::kPi;
using ::testing::HasSubstr;

// The real URDF text with each `from` replaced by its `to` (each `from` must occur exactly once).
std::string edited(const std::vector<std::pair<std::string, std::string>>& replacements) {
  std::string text = readText(cellUrdfPath("ur5"));
  for (const auto& [from, to] : replacements) {
    const auto at = text.find(from);
    if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
      ADD_FAILURE() << "test setup: '" << from << "' is not in the URDF exactly once";
      continue;
    }
    text.replace(at, from.size(), to);
  }
  return text;
}

std::string edited(const std::string& from, const std::string& to) { return edited({{from, to}}); }

// A fresh folder per test, removed afterwards.
class UrdfFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("busboy_urdf_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) {
    writeText(dir_ / name, text);
    return dir_ / name;
  }
  // Loading `text` from a temporary file must throw a UrdfError whose message contains the
  // file's path and every one of `parts`.
  void expectRejected(const std::string& text, const std::vector<std::string>& parts) {
    const fs::path file = write("robot.urdf", text);
    try {
      loadUrdfRobot(file, {resourceDirectory()});
      ADD_FAILURE() << "accepted";
    } catch (const UrdfError& e) {
      EXPECT_THAT(e.what(), HasSubstr(file.string()));
      for (const std::string& p : parts) EXPECT_THAT(e.what(), HasSubstr(p));
    }
  }
  fs::path dir_;
};

void expectParametersEqual(const UrParameters& got, const UrParameters& want) {
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    EXPECT_NEAR(got.d[i], want.d[i], 1e-12) << "d" << i + 1;
    EXPECT_NEAR(got.a[i], want.a[i], 1e-12) << "a" << i + 1;
    EXPECT_NEAR(got.alpha[i], want.alpha[i], 1e-12) << "alpha" << i + 1;
    EXPECT_NEAR(got.lower[i], want.lower[i], 1e-12) << "lower" << i + 1;
    EXPECT_NEAR(got.upper[i], want.upper[i], 1e-12) << "upper" << i + 1;
    EXPECT_NEAR(got.max_speed[i], want.max_speed[i], 1e-12) << "speed" << i + 1;
  }
}

TEST(UrdfRobot, CellUrdfGivesTheUr5Parameters) {
  const UrdfRobot robot = loadUrdfRobot(cellUrdfPath("ur5"), {resourceDirectory()});
  expectParametersEqual(robot.model.parameters(), ur5Parameters());
  EXPECT_LT((robot.model.baseInTable().translation() - Eigen::Vector3d(0, -0.42, 0)).norm(), 1e-12);
  EXPECT_TRUE(robot.model.baseInTable().linear().isIdentity(1e-12));
  EXPECT_NEAR(robot.model.toolOffset(), 0.16, 1e-12);
}

TEST(UrdfRobot, VisualsNameExistingMeshes) {
  const UrdfRobot robot = loadUrdfRobot(cellUrdfPath("ur5"), {resourceDirectory()});
  std::set<std::string> links;
  for (const LinkVisual& v : robot.visuals) {
    links.insert(v.link);
    EXPECT_TRUE(fs::is_regular_file(v.mesh)) << v.link << ": " << v.mesh;
    EXPECT_EQ(v.mesh.extension(), ".obj");
  }
  const std::set<std::string> expected{
      "table",         "floor",          "bin",          "camera_link",  "base_link",
      "shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link",
      "wrist_3_link",  "gripper_base",   "left_finger",  "right_finger"};
  EXPECT_EQ(links, expected);
  for (const LinkVisual& v : robot.visuals) {
    if (v.link == "base_link") {
      EXPECT_TRUE(fs::equivalent(v.mesh, resourceDirectory() / "meshes/ur5/base_link.obj"));
      // urdfdom keeps colours as float.
      EXPECT_NEAR(v.rgba[0], 0.75, 1e-6);
      EXPECT_NEAR(v.rgba[1], 0.77, 1e-6);
      EXPECT_NEAR(v.rgba[2], 0.80, 1e-6);
      EXPECT_NEAR(v.rgba[3], 1.0, 1e-6);
    }
  }
}

TEST(UrdfRobot, Ur5eUrdfGivesTheUr5eParameters) {
  const UrdfRobot robot = loadUrdfRobot(cellUrdfPath("ur5e"), {resourceDirectory()});
  expectParametersEqual(robot.model.parameters(), ur5eParameters());
  // The UR5e's longer d4 (0.133) needs its base further back than the UR5's: at y = -0.44.
  EXPECT_LT((robot.model.baseInTable().translation() - Eigen::Vector3d(0, -0.44, 0)).norm(), 1e-12);
  for (const LinkVisual& v : robot.visuals) {
    if (v.link == "forearm_link") {
      EXPECT_EQ(v.mesh.parent_path().filename(), "ur5e");
    }
  }
}

TEST(UrdfRobot, LoadedModelHasTheDefaultCellKinematics) {
  const UrdfRobot robot = loadUrdfRobot(cellUrdfPath("ur5"), {resourceDirectory()});
  const RobotModel reference = defaultCellRobot();
  Rng rng(5);
  for (int n = 0; n < 200; ++n) {
    const JointVector q = test::randomJoints(rng, -2 * kPi, 2 * kPi);
    const Eigen::Isometry3d a = toolPose(robot.model, q);
    const Eigen::Isometry3d b = toolPose(reference, q);
    EXPECT_LT(test::positionDistance(a, b), 1e-12);
    EXPECT_LT(test::rotationDistance(a.linear(), b.linear()), 1e-9);
    EXPECT_TRUE(flangePose(robot.model, q).isApprox(flangePose(reference, q), 1e-12));
  }
}

TEST_F(UrdfFiles, MissingFileIsNamed) {
  const fs::path missing = dir_ / "no_such.urdf";
  try {
    loadUrdfRobot(missing, {resourceDirectory()});
    ADD_FAILURE() << "accepted";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing.string()));
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
}

TEST_F(UrdfFiles, MalformedXmlIsRejected) {
  expectRejected("<robot name=\"broken\"><link name=\"a\"></robot", {"not a valid URDF"});
}

TEST_F(UrdfFiles, MissingElbowJointIsNamed) {
  expectRejected(edited("name=\"elbow_joint\"", "name=\"elbow_joint_renamed\""),
                 {"elbow_joint", "missing"});
}

TEST_F(UrdfFiles, MissingMeshNamesTheLinkAndThePath) {
  expectRejected(edited("package://busboy/meshes/ur5/wrist_2_link.obj",
                        "package://busboy/meshes/ur5/no_such_mesh.obj"),
                 {"wrist_2_link", "meshes/ur5/no_such_mesh.obj"});
}

TEST_F(UrdfFiles, JointOriginNotInDhFormIsRejected) {
  expectRejected(edited("<origin xyz=\"-0.425 0 0\" rpy=\"0 0 0\"/>",
                        "<origin xyz=\"-0.425 0.01 0\" rpy=\"0 0 0\"/>"),
                 {"elbow_joint", "origin", "not of the UR form"});
}

TEST_F(UrdfFiles, JointOriginWithYawIsRejected) {
  expectRejected(edited("<origin xyz=\"-0.39225 0 0\" rpy=\"0 0 0\"/>",
                        "<origin xyz=\"-0.39225 0 0\" rpy=\"0 0 0.2\"/>"),
                 {"wrist_1_joint", "not of the UR form"});
}

TEST_F(UrdfFiles, TiltedAxisIsRejected) {
  const std::string text =
      edited("<origin xyz=\"-0.39225 0 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 0 1\"/>",
             "<origin xyz=\"-0.39225 0 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 1 0\"/>");
  expectRejected(text, {"wrist_1_joint", "axis"});
}

TEST_F(UrdfFiles, MissingTcpIsNamed) {
  expectRejected(edited({{"<link name=\"tcp\"/>", "<link name=\"tool0\"/>"},
                         {"<child link=\"tcp\"/>", "<child link=\"tool0\"/>"}}),
                 {"link 'tcp' is missing"});
}

// Found by tests/fuzz/fuzz_urdf (the cell's URDF, mutated; the input is in
// tests/fuzz/corpus/fuzz_urdf/): urdfdom takes a joint that holds a link on itself, whose links
// then hang on no path from the root, and the loader threw std::out_of_range (map::at).
TEST_F(UrdfFiles, AJointThatHoldsALinkOnItselfIsRejected) {
  expectRejected(edited("<parent link=\"wrist_1_link\"/><child link=\"wrist_2_link\"/>",
                        "<parent link=\"wrist_2_link\"/><child link=\"wrist_2_link\"/>"),
                 {"hangs on no path from the root 'table'", "close a loop"});
}

// A joint back up the chain gives a link two parents: the loader walked the loop for ever.
TEST_F(UrdfFiles, AJointThatClosesALoopIsRejected) {
  expectRejected(edited("  <joint name=\"wrist_3_to_flange\" type=\"fixed\">",
                        "  <joint name=\"loop_back\" type=\"fixed\">\n"
                        "    <parent link=\"wrist_3_link\"/><child link=\"wrist_1_link\"/>\n"
                        "  </joint>\n"
                        "  <joint name=\"wrist_3_to_flange\" type=\"fixed\">"),
                 {"link 'wrist_1_link' is the child of more than one joint"});
}

// Found by tests/fuzz/fuzz_urdf: two seeds spliced, ending in a UTF-8 sequence cut short (0xDA,
// a two-byte lead, at the very end). TinyXML, under urdfdom, took the lead byte's length on trust
// and read past the end of the text (AddressSanitizer: heap-buffer-overflow).
constexpr const char* kSplicedUrdfHead = R"(<?xml version="1.0"?>
<!-- The busboy cell with a UR5E: written by resources/make_cell_description.py. Table frame at the centre of the table top, z up. -->
<robot name="busboy_cell_ur5e">
  <link name="table">
    <visual><geometry><mesh filename="package://busboy/meshes/cell/table.obj"/><?xml version="1.0"?>
<!-- Test fixture: a UR5 in the form of the official ur_description URDF (xacro output):
     joint origins not in DH form, base_link turned half a turn against the DH base, "flange"
     with x out of the flange, "tool0" with z out of it. Written for busboy from the published
     DH parameters and mesh offsets. -->
<robot name="ur5">
  <link name="world"/>
  <joint name="base_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_link"/>
  <link name="base_link_inertia">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5/visual/base.dae"/></geometry>
      <material name="LightGrey"><color rgba="0.7 0.7 0.7 1.0"/></material>
    </visual>
  </link>
  <link name="shoulder_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5/visual/shoulder.dae"/></geometry>
      <material name="LightGrey"><color rgba=")";

TEST_F(UrdfFiles, TextThatIsNotUtf8IsRejectedBeforeParsing) {
  const std::string text = kSplicedUrdfHead + std::string(49, '\xda') + "</g\xda";
  ASSERT_EQ(text.size(), 1448u);
  expectRejected(text, {"not a valid URDF: byte 1395 is not UTF-8"});
}

TEST_F(UrdfFiles, LimitsAndBasePoseComeFromTheFile) {
  const std::string limit =
      "<limit lower=\"-6.283185307179586\" upper=\"6.283185307179586\" velocity=\"3.141592653589793\" effort=\"28\"/>\n  </joint>\n  <link name=\"flange\"/>";
  const fs::path file = write(
      "robot.urdf",
      edited(
          {{"<origin xyz=\"0 -0.42 0\" rpy=\"0 0 0\"/>",
            "<origin xyz=\"0.1 -0.5 0.02\" rpy=\"0 0 1.5707963267948966\"/>"},
           {limit,
            "<limit lower=\"-3.0\" upper=\"2.5\" velocity=\"2.0\" effort=\"28\"/>\n  </joint>\n  <link name=\"flange\"/>"}}));
  const UrdfRobot robot = loadUrdfRobot(file, {resourceDirectory()});
  const UrParameters& p = robot.model.parameters();
  EXPECT_DOUBLE_EQ(p.lower[5], -3.0);
  EXPECT_DOUBLE_EQ(p.upper[5], 2.5);
  EXPECT_DOUBLE_EQ(p.max_speed[5], 2.0);
  EXPECT_DOUBLE_EQ(p.upper[4], 2 * kPi);
  Eigen::Isometry3d base = test::translation(0.1, -0.5, 0.02);
  base.rotate(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(robot.model.baseInTable().isApprox(base, 1e-12));
  const JointVector q{0.3, -1.0, 1.2, -0.4, 0.8, 0.1};
  const RobotModel reference(ur5Parameters(), base, 0.16);
  EXPECT_TRUE(toolPose(robot.model, q).isApprox(toolPose(reference, q), 1e-12));
}

TEST_F(UrdfFiles, RelativeMeshResolvesAgainstTheUrdfFolder) {
  writeText(dir_ / "local/wrist.obj", "# mesh\n");
  const fs::path file = write(
      "robot.urdf", edited("package://busboy/meshes/ur5/wrist_2_link.obj", "local/wrist.obj"));
  const UrdfRobot robot = loadUrdfRobot(file, {resourceDirectory()});
  bool found = false;
  for (const LinkVisual& v : robot.visuals) {
    if (v.link == "wrist_2_link") {
      found = true;
      EXPECT_EQ(v.mesh, dir_ / "local/wrist.obj");
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(UrdfFiles, CopiedUrdfLoadsWithTheResourceSearchPath) {
  // The real file in another folder: its package:// meshes resolve only through the search path.
  const fs::path file = write("copy.urdf", readText(cellUrdfPath("ur5")));
  const UrdfRobot robot = loadUrdfRobot(file, {resourceDirectory()});
  expectParametersEqual(robot.model.parameters(), ur5Parameters());
  EXPECT_THROW(loadUrdfRobot(file, {}), UrdfError);
}

TEST(ResolveMeshPath, PackageAgainstEntryRest) {
  const fs::path resolved = resolveMeshPath("package://busboy/meshes/ur5/base_link.obj",
                                            "/nonexistent", {resourceDirectory()});
  EXPECT_TRUE(fs::equivalent(resolved, resourceDirectory() / "meshes/ur5/base_link.obj"));
}

TEST(ResolveMeshPath, PackageAgainstTheParentNeedsAFolderNamedAfterThePackage) {
  const fs::path parent = resourceDirectory().parent_path();
  ASSERT_FALSE(fs::exists(parent / "busboy")) << "test assumes no busboy folder in " << parent;
  try {
    resolveMeshPath("package://busboy/meshes/ur5/base_link.obj", "/nonexistent", {parent});
    ADD_FAILURE() << "resolved without a busboy folder";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), HasSubstr("package://busboy/meshes/ur5/base_link.obj"));
    EXPECT_THAT(e.what(), HasSubstr((parent / "meshes/ur5/base_link.obj").string()));
    EXPECT_THAT(e.what(), HasSubstr((parent / "busboy/meshes/ur5/base_link.obj").string()));
  }
}

TEST_F(UrdfFiles, PackageAgainstEntryNameRest) {
  writeText(dir_ / "busboy/meshes/ur5/base_link.obj", "# mesh\n");
  const fs::path resolved = resolveMeshPath("package://busboy/meshes/ur5/base_link.obj",
                                            "/nonexistent", {dir_ / "empty", dir_});
  EXPECT_EQ(resolved, dir_ / "busboy/meshes/ur5/base_link.obj");
}

TEST_F(UrdfFiles, RelativePathsResolveAgainstTheUrdfFolderFirst) {
  writeText(dir_ / "urdf/meshes/a.obj", "# in the URDF folder\n");
  writeText(dir_ / "extra/meshes/a.obj", "# in a search entry\n");
  writeText(dir_ / "extra/meshes/b.obj", "# only in a search entry\n");
  EXPECT_EQ(resolveMeshPath("meshes/a.obj", dir_ / "urdf", {dir_ / "extra"}),
            dir_ / "urdf/meshes/a.obj");
  EXPECT_EQ(resolveMeshPath("meshes/b.obj", dir_ / "urdf", {dir_ / "extra"}),
            dir_ / "extra/meshes/b.obj");
  const fs::path absolute = dir_ / "extra/meshes/b.obj";
  EXPECT_EQ(resolveMeshPath(absolute.string(), "/nonexistent", {}), absolute);
  EXPECT_EQ(resolveMeshPath("file://" + absolute.string(), "/nonexistent", {}), absolute);
}

TEST_F(UrdfFiles, UnresolvedMeshListsWhatWasSearched) {
  try {
    resolveMeshPath("meshes/missing.obj", dir_ / "urdf", {dir_ / "extra"});
    ADD_FAILURE() << "resolved";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), HasSubstr("meshes/missing.obj"));
    EXPECT_THAT(e.what(), HasSubstr((dir_ / "urdf/meshes/missing.obj").string()));
    EXPECT_THAT(e.what(), HasSubstr((dir_ / "extra/meshes/missing.obj").string()));
  }
  try {
    resolveMeshPath("package://busboy/meshes/x.obj", dir_, {});
    ADD_FAILURE() << "resolved";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), HasSubstr("search path is empty"));
  }
}

TEST(ResourceDirectory, HoldsTheCellUrdfs) {
  EXPECT_TRUE(fs::is_regular_file(cellUrdfPath("ur5")));
  EXPECT_TRUE(fs::is_regular_file(cellUrdfPath()));
  EXPECT_TRUE(fs::is_regular_file(cellUrdfPath("ur5e")));
  EXPECT_EQ(cellUrdfPath("ur5"), resourceDirectory() / "urdf" / "ur5_cell.urdf");
}

}  // namespace
}  // namespace busboy
