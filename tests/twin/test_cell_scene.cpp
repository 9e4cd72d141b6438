// The cell scene graph: the UR5's links posed as forward kinematics poses them, the fingers at
// the gripper's opening, tableware replaced by setTable; and the errors of missing or bad files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include <osg/Geometry>

#include "kinematics/inverse_kinematics.h"
#include "kinematics/robot_model.h"
#include "mesh_library.h"
#include "twin_test_support.h"

namespace busboy {
namespace {

namespace fs = std::filesystem;
using test::depthAt;
using test::nearest;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

class CellSceneArm : public test::TwinTest {};

std::vector<JointVector> jointVectors(const JointVector& home) {
  return {home, JointVector{}, JointVector{0.3, -1.2, 1.5, -1.9, -kPi / 2, 0.4},
          JointVector{-1.1, -2.0, 2.1, -1.6, -1.4, 2.5},
          JointVector{2.4, -0.6, -1.0, 0.7, 1.2, -3.0}};
}

TEST_F(CellSceneArm, TheToolFrameMatchesForwardKinematics) {
  const UrdfRobot robot = test::loadCellRobot();
  const RobotModel cell_robot = defaultCellRobot();
  for (const JointVector& q : jointVectors(home())) {
    SCOPED_TRACE(::testing::PrintToString(q));
    scene().setArm(q, 0.05);
    EXPECT_EQ(scene().arm(), q);
    const Eigen::Isometry3d in_scene = scene().linkPose("tcp");
    for (const Eigen::Isometry3d& fk : {toolPose(robot.model, q), toolPose(cell_robot, q)}) {
      EXPECT_LT((in_scene.translation() - fk.translation()).norm(), 1e-3)
          << "scene " << in_scene.translation().transpose() << " vs kinematics "
          << fk.translation().transpose();
      EXPECT_LT(Eigen::AngleAxisd(in_scene.linear().transpose() * fk.linear()).angle(), 1e-6);
    }
    const Eigen::Isometry3d flange = scene().linkPose("flange");
    EXPECT_LT((flange.translation() - flangePose(robot.model, q).translation()).norm(), 1e-3);
  }
}

// The jaws close along the tool's x axis; the left and right fingers sit `width` apart, clamped
// to the 2F-85's stroke.
TEST_F(CellSceneArm, TheFingersFollowTheGripperWidth) {
  const JointVector q{0.3, -1.2, 1.5, -1.9, -kPi / 2, 0.4};
  for (const auto& [width, expected] : std::vector<std::pair<double, double>>{
           {0.0, 0.0}, {0.02, 0.02}, {0.05, 0.05}, {0.085, 0.085}, {0.12, 0.085}, {-0.01, 0.0}}) {
    SCOPED_TRACE(width);
    scene().setArm(q, width);
    const Eigen::Isometry3d tool = scene().linkPose("tcp");
    const Eigen::Vector3d apart = scene().linkPose("left_finger").translation() -
                                  scene().linkPose("right_finger").translation();
    EXPECT_NEAR(apart.norm(), expected, 1e-9);
    EXPECT_NEAR(apart.dot(tool.linear().col(0)), expected, 1e-9);
    // Midway between the fingers is the gripper's axis.
    const Eigen::Vector3d middle = 0.5 * (scene().linkPose("left_finger").translation() +
                                          scene().linkPose("right_finger").translation());
    EXPECT_LT((middle - scene().linkPose("gripper_base").translation()).norm(), 1e-9);
  }
}

TEST_F(CellSceneArm, AnUnknownLinkIsAnError) {
  try {
    (void)scene().linkPose("sixth_finger");
    FAIL() << "no exception";
  } catch (const TwinError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sixth_finger"));
  }
}

// setTable replaces the tableware: an item drawn once is gone after an empty table is set.
TEST_F(CellSceneArm, SetTableReplacesTheTableware) {
  const Item cup = test::cup("cup-1", 0.1, 0.1);
  RgbdFrame f = shoot(test::tableWith({{cup}}));
  const Eigen::Vector2d rim = test::predictedPixel(f, {cup.x + 0.0435, cup.y, 0.09});
  EXPECT_NEAR(depthAt(f, nearest(rim.x()), nearest(rim.y())), 740.0, 3.0);
  f = shoot(test::tableWith({{test::bowl("bowl-1", -0.2, -0.1)}}));
  EXPECT_NEAR(depthAt(f, nearest(rim.x()), nearest(rim.y())), 830.0, 2.0);
  f = shoot(TableState(defaultCell().table));
  const Eigen::Vector2d bowl = test::predictedPixel(f, {-0.2, -0.1, 0.005});
  EXPECT_NEAR(depthAt(f, nearest(bowl.x()), nearest(bowl.y())), 830.0, 2.0);
}

// The arm moved over the table is seen: straight down through the tool point, 0.25 m above
// the table, the camera reads the gripper or the wrist above it.
TEST_F(CellSceneArm, TheArmOverTheTableIsSeen) {
  const UrdfRobot robot = test::loadCellRobot();
  const IkResult ik = inverseKinematics(robot.model, topDownToolPose({0.1, 0.05, 0.25}, 0.0));
  const auto solution = nearestSolution(robot.model, ik, home());
  ASSERT_TRUE(solution.has_value()) << ik.reason;
  const JointVector q = *solution;
  scene().setArm(q, 0.085);
  Rng rng(1);
  const RgbdFrame f = camera().capture(scene(), rng);
  const Eigen::Isometry3d tool = toolPose(robot.model, q);
  const Eigen::Vector2d px = test::predictedPixel(f, tool.translation());
  ASSERT_TRUE(test::inside(f, nearest(px.x()), nearest(px.y())));
  EXPECT_LT(depthAt(f, nearest(px.x()), nearest(px.y())), 830.0 - 1000.0 * tool.translation().z())
      << "tool at " << tool.translation().transpose();
}

TEST(MeshLibrary, AMissingFileIsAnErrorNamingIt) {
  MeshLibrary meshes;
  const fs::path missing = fs::temp_directory_path() / "busboy_no_such_mesh.obj";
  try {
    (void)meshes.load(missing);
    FAIL() << "no exception";
  } catch (const TwinError& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing.string()));
    EXPECT_THAT(e.what(), HasSubstr("not found"));
  }
}

TEST(MeshLibrary, AGarbageFileIsAnErrorNamingIt) {
  const test::TempDir dir;
  MeshLibrary meshes;
  for (const char* name : {"garbage.obj", "garbage.stl", "garbage.dae"}) {
    const fs::path file = dir.path() / name;
    std::ofstream(file) << "this is not a mesh \x01\x02\x03 {{{ <<<\n";
    try {
      (void)meshes.load(file);
      ADD_FAILURE() << name << ": no exception";
    } catch (const TwinError& e) {
      EXPECT_THAT(e.what(), HasSubstr(file.string()));
    }
  }
}

TEST(MeshLibrary, LoadsAFileOnce) {
  MeshLibrary meshes;
  const fs::path fork = resourceDirectory() / "meshes" / "tableware" / "fork.obj";
  const auto a = meshes.load(fork);
  ASSERT_TRUE(a.valid());
  EXPECT_GT(a->getNumDrawables(), 0u);
  EXPECT_EQ(meshes.load(fork).get(), a.get());
}

// Two libraries (the twin view's and the camera rig's) read a file once between them, but each
// has geometry of its own, since each is drawn by its own renderer's thread.
TEST(MeshLibrary, TwoLibrariesHaveEqualGeometryOfTheirOwn) {
  const fs::path fork = resourceDirectory() / "meshes" / "tableware" / "fork.obj";
  MeshLibrary first;
  MeshLibrary second;
  const auto a = first.load(fork);
  const auto b = second.load(fork);
  ASSERT_EQ(a->getNumDrawables(), b->getNumDrawables());
  for (unsigned i = 0; i < a->getNumDrawables(); ++i) {
    const auto* ga = a->getDrawable(i)->asGeometry();
    const auto* gb = b->getDrawable(i)->asGeometry();
    ASSERT_NE(ga, gb);
    ASSERT_NE(ga->getVertexArray(), gb->getVertexArray());
    const auto* va = dynamic_cast<const osg::Vec3Array*>(ga->getVertexArray());
    const auto* vb = dynamic_cast<const osg::Vec3Array*>(gb->getVertexArray());
    ASSERT_TRUE(va && vb);
    EXPECT_EQ(va->asVector(), vb->asVector());
    EXPECT_EQ(ga->getNormalArray()->getNumElements(), va->size());
  }
}

// The process keeps what it read by the file's size and time: a mesh rewritten in place is read
// again by a new library, and one that became garbage is an error again.
TEST(MeshLibrary, AFileRewrittenInPlaceIsReadAgain) {
  const test::TempDir dir;
  const fs::path file = dir.path() / "part.obj";
  std::ofstream(file) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const auto triangles = [](const osg::ref_ptr<osg::Geode>& g) {
    return g->getDrawable(0)->asGeometry()->getPrimitiveSet(0)->getNumIndices() / 3;
  };
  EXPECT_EQ(triangles(MeshLibrary().load(file)), 1u);
  std::ofstream(file) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
  EXPECT_EQ(triangles(MeshLibrary().load(file)), 2u);
  std::ofstream(file) << "this is not a mesh \x01\x02 {{{\n";
  EXPECT_THROW((void)MeshLibrary().load(file), TwinError);
}

TEST(CellSceneFiles, ATablewareFolderWithoutTheForkIsAnErrorNamingIt) {
  const test::TempDir dir;
  for (const char* name :
       {"spoon.obj", "fork_flat.obj", "fork_neck.obj", "spoon_flat.obj", "spoon_neck.obj"}) {
    fs::copy_file(resourceDirectory() / "meshes" / "tableware" / name, dir.path() / name);
  }
  try {
    CellScene scene(test::loadCellRobot(), defaultCell(), dir.path());
    FAIL() << "no exception";
  } catch (const TwinError& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir.path() / "fork.obj").string()));
  }
}

TEST(CellSceneFiles, AnUnreadableUrdfIsAnUrdfError) {
  const test::TempDir dir;
  const fs::path urdf = dir.path() / "broken.urdf";
  std::ofstream(urdf) << "<robot name=\"broken\"><link name=\"table\"></robot";
  try {
    (void)loadUrdfRobot(urdf, {resourceDirectory()});
    FAIL() << "no exception";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), HasSubstr(urdf.string()));
  }
}

}  // namespace
}  // namespace busboy
