// Meshes land where RViz puts them: a Collada file keeps its own coordinates whatever its
// <up_axis> says (assimp would turn a Z_UP file a quarter turn to Y_UP), its <unit meter> scales
// it to metres and its node transforms apply; an STL loads as it is.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <osg/BoundingBox>

#include "../support/temp_dir.h"
#include "../support/text_file.h"
#include "headless_gl.h"
#include "mesh_library.h"

namespace busboy {
namespace {

using busboy::test::writeText;

namespace fs = std::filesystem;

// A box from `lo` to `hi` (file units) in a Collada document with the given up axis and unit,
// its node moved by `translate` (file units).
std::string colladaBox(const std::string& up_axis, double unit_meter, const osg::Vec3d& lo,
                       const osg::Vec3d& hi, const osg::Vec3d& translate = {0, 0, 0}) {
  std::ostringstream positions;
  for (int k = 0; k < 8; ++k) {
    positions << ((k & 1) ? hi.x() : lo.x()) << " " << ((k & 2) ? hi.y() : lo.y()) << " "
              << ((k & 4) ? hi.z() : lo.z()) << " ";
  }
  // Two triangles per face of the box, corners numbered by bits x=1, y=2, z=4.
  const std::string triangles =
      "0 2 1 1 2 3 4 5 6 5 7 6 0 1 4 1 5 4 2 6 3 3 6 7 0 4 2 2 4 6 1 3 5 3 7 5";
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      << "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
      << "  <asset><unit name=\"unit\" meter=\"" << unit_meter << "\"/><up_axis>" << up_axis
      << "</up_axis></asset>\n"
      << "  <library_geometries><geometry id=\"box\"><mesh>\n"
      << "    <source id=\"box-pos\"><float_array id=\"box-pos-array\" count=\"24\">"
      << positions.str() << "</float_array>\n"
      << "      <technique_common><accessor source=\"#box-pos-array\" count=\"8\" stride=\"3\">"
      << "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/>"
      << "</accessor></technique_common></source>\n"
      << "    <vertices id=\"box-vtx\"><input semantic=\"POSITION\" source=\"#box-pos\"/></vertices>\n"
      << "    <triangles count=\"12\"><input semantic=\"VERTEX\" source=\"#box-vtx\" offset=\"0\"/><p>"
      << triangles << "</p></triangles>\n"
      << "  </mesh></geometry></library_geometries>\n"
      << "  <library_visual_scenes><visual_scene id=\"scene\"><node id=\"part\"><translate>"
      << translate.x() << " " << translate.y() << " " << translate.z()
      << "</translate><instance_geometry url=\"#box\"/></node>"
      << "</visual_scene></library_visual_scenes>\n"
      << "  <scene><instance_visual_scene url=\"#scene\"/></scene>\n"
      << "</COLLADA>\n";
  return out.str();
}

void expectBox(const osg::BoundingBox& box, const osg::Vec3d& lo, const osg::Vec3d& hi) {
  constexpr double kTol = 1e-5;
  EXPECT_NEAR(box.xMin(), lo.x(), kTol);
  EXPECT_NEAR(box.yMin(), lo.y(), kTol);
  EXPECT_NEAR(box.zMin(), lo.z(), kTol);
  EXPECT_NEAR(box.xMax(), hi.x(), kTol);
  EXPECT_NEAR(box.yMax(), hi.y(), kTol);
  EXPECT_NEAR(box.zMax(), hi.z(), kTol);
}

TEST(MeshOrientation, ColladaZUpKeepsItsOwnCoordinates) {
  test::TempDir dir;
  // A box standing 0.1 to 0.3 above its origin: RViz shows it above, not turned onto -y.
  writeText(dir.path() / "zup.dae",
            colladaBox("Z_UP", 1.0, {-0.01, -0.02, 0.1}, {0.01, 0.02, 0.3}));
  MeshLibrary meshes;
  expectBox(meshes.load(dir.path() / "zup.dae")->getBoundingBox(), {-0.01, -0.02, 0.1},
            {0.01, 0.02, 0.3});
}

TEST(MeshOrientation, ColladaYUpKeepsItsOwnCoordinatesToo) {
  test::TempDir dir;
  writeText(dir.path() / "yup.dae", colladaBox("Y_UP", 1.0, {0.0, 0.1, 0.0}, {0.05, 0.2, 0.02}));
  MeshLibrary meshes;
  expectBox(meshes.load(dir.path() / "yup.dae")->getBoundingBox(), {0.0, 0.1, 0.0},
            {0.05, 0.2, 0.02});
}

TEST(MeshOrientation, ColladaUnitAndNodeTransformApply) {
  test::TempDir dir;
  // Millimetres: the box 100 to 300 mm up, its node moved 50 mm along +x.
  writeText(dir.path() / "mm.dae",
            colladaBox("Z_UP", 0.001, {-10, -20, 100}, {10, 20, 300}, {50, 0, 0}));
  MeshLibrary meshes;
  expectBox(meshes.load(dir.path() / "mm.dae")->getBoundingBox(), {0.04, -0.02, 0.1},
            {0.06, 0.02, 0.3});
}

TEST(MeshOrientation, StlLoadsAsItIs) {
  test::TempDir dir;
  writeText(
      dir.path() / "part.stl",
      "solid part\n"
      "facet normal 0 0 1\n outer loop\n  vertex 0 0 0.1\n  vertex 0.2 0 0.1\n  vertex 0 0.05 0.3\n endloop\nendfacet\n"
      "facet normal 0 0 1\n outer loop\n  vertex 0.2 0 0.1\n  vertex 0.2 0.05 0.3\n  vertex 0 0.05 0.3\n endloop\nendfacet\n"
      "endsolid part\n");
  MeshLibrary meshes;
  expectBox(meshes.load(dir.path() / "part.stl")->getBoundingBox(), {0, 0, 0.1}, {0.2, 0.05, 0.3});
}

}  // namespace
}  // namespace busboy
