// Tests of cell files (model/cell_file.h): the default cell, round trips, the defaults of
// optional fields, rotations as matrices and quaternions, and every refusal's message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "model/cell_file.h"
#include "model/tableware.h"

namespace busboy {
namespace {

using nlohmann::json;
using testing::HasSubstr;

constexpr const char* kCellSource = "cell.json";

std::string messageOf(const json& doc) {
  try {
    (void)parseCellFile(doc.dump(), kCellSource);
  } catch (const CellFileError& e) {
    return e.what();
  }
  return "(accepted)";
}

json minimal() {
  json doc = cellFileToJson(defaultCellFile());
  for (const char* optional : {"table", "bin", "gripper", "tableware"}) doc.erase(optional);
  doc["robot"].erase("tcp_offset");
  return doc;
}

void expectSamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  EXPECT_TRUE(a.matrix() == b.matrix()) << a.matrix() << "\nvs\n" << b.matrix();
}

void expectSameCell(const CellFile& a, const CellFile& b) {
  const CellParameters& x = a.cell;
  const CellParameters& y = b.cell;
  EXPECT_EQ(x.table, y.table);
  EXPECT_EQ(x.tableware.cups, y.tableware.cups);
  EXPECT_EQ(x.tableware.bowls, y.tableware.bowls);
  EXPECT_EQ(x.tableware.nesting, y.tableware.nesting);
  EXPECT_EQ(x.tableware.utensil.length, y.tableware.utensil.length);
  EXPECT_EQ(x.tableware.utensil.width, y.tableware.utensil.width);
  EXPECT_EQ(x.tableware.utensil.highest_point, y.tableware.utensil.highest_point);
  EXPECT_EQ(x.tableware.utensil.thickness, y.tableware.utensil.thickness);
  EXPECT_EQ(x.tableware.same_kind_nesting_rise, y.tableware.same_kind_nesting_rise);
  EXPECT_EQ(x.tableware.floor_thickness, y.tableware.floor_thickness);
  EXPECT_EQ(x.gripper.max_opening, y.gripper.max_opening);
  EXPECT_EQ(x.gripper.jaw_height, y.gripper.jaw_height);
  EXPECT_EQ(x.gripper.rim_grasp_depth, y.gripper.rim_grasp_depth);
  EXPECT_EQ(x.bin.centre, y.bin.centre);
  EXPECT_EQ(x.bin.opening_x, y.bin.opening_x);
  EXPECT_EQ(x.bin.opening_y, y.bin.opening_y);
  EXPECT_EQ(x.bin.rim_z, y.bin.rim_z);
  EXPECT_EQ(x.camera_height, y.camera_height);
  EXPECT_EQ(x.robot_base, y.robot_base);
  EXPECT_EQ(x.tcp_offset, y.tcp_offset);
  EXPECT_EQ(a.intrinsics, b.intrinsics);
  expectSamePose(a.camera_to_table, b.camera_to_table);
  expectSamePose(a.base_in_table, b.base_in_table);
  EXPECT_EQ(a.arm, b.arm);
  EXPECT_EQ(a.camera_reprojection_error_px, b.camera_reprojection_error_px);
  EXPECT_EQ(a.base_fit_residual_m, b.base_fit_residual_m);
}

// A cell unlike the default in every field, as a calibration would leave it.
CellFile calibratedCell() {
  CellFile f = defaultCellFile();
  f.intrinsics = CameraIntrinsics{848, 480, 431.3, 430.9, 425.1, 239.7};
  f.camera_to_table.linear() = (Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  f.camera_to_table.translation() = Eigen::Vector3d(0.013, -0.021, 0.8315);
  f.base_in_table.linear() = Eigen::AngleAxisd(0.012, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.base_in_table.translation() = Eigen::Vector3d(0.004, -0.4391, -0.002);
  f.arm = "ur5e";
  f.camera_reprojection_error_px = 0.37;
  f.base_fit_residual_m = 0.0012;
  f.cell.table = TableSize{0.9, 0.6};
  f.cell.bin = BinGeometry{Vec2{0.7, -0.1}, 0.35, 0.25, 0.12};
  f.cell.gripper = GripperDimensions{0.08, 0.04, 0.012};
  f.cell.tableware.cups = {DishDimensions{0.041, 0.03, 0.1, 0.0025, "mug"},
                           DishDimensions{0.03, 0.022, 0.06, 0.002, "espresso"}};
  f.cell.tableware.bowls = {DishDimensions{0.09, 0.055, 0.065, 0.004, "bowl"}};
  f.cell.tableware.nesting = {NestingRise{"espresso", "mug", 0.031}};
  f.cell.tableware.utensil = UtensilDimensions{0.19, 0.02, 0.012, 0.004};
  f.cell.tableware.same_kind_nesting_rise = 0.018;
  f.cell.tableware.floor_thickness = 0.006;
  f.cell.tcp_offset = 0.17;
  f.cell.camera_height = f.camera_to_table.translation().z();
  f.cell.robot_base = Vec2{0.004, -0.4391};
  return f;
}

TEST(CellFile, TheDefaultIsTheDesignsCell) {
  const CellFile f = defaultCellFile();
  EXPECT_EQ(f.cell.table, defaultCell().table);
  EXPECT_EQ(f.intrinsics, CameraIntrinsics{});
  expectSamePose(f.camera_to_table, overheadCameraPose());
  EXPECT_EQ(f.base_in_table.translation(), Eigen::Vector3d(0.0, -0.42, 0.0));
  EXPECT_TRUE(f.base_in_table.linear().isIdentity());
  EXPECT_EQ(f.arm, "ur5");
  EXPECT_FALSE(f.camera_reprojection_error_px);
  EXPECT_FALSE(f.base_fit_residual_m);
  EXPECT_NO_THROW(validateCellFile(f, kCellSource));
}

TEST(CellFile, WritesThenReadsTheSameValues) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("busboy-cell-" + std::to_string(getpid()) + ".json");
  for (const CellFile& f : {defaultCellFile(), calibratedCell()}) {
    writeCellFile(path, f);
    expectSameCell(readCellFile(path), f);
  }
  std::ifstream in(path);
  const json written = json::parse(in);
  EXPECT_EQ(written["format"], "busboy-cell");
  EXPECT_EQ(written["version"], 2);
  EXPECT_EQ(written["camera"]["calibration"]["reprojection_error_px"], 0.37);
  EXPECT_EQ(written["tableware"]["cups"].size(), 2u);
  EXPECT_EQ(written["tableware"]["cups"][1]["name"], "espresso");
  EXPECT_EQ(written["tableware"]["nesting"][0]["rise"], 0.031);
  std::filesystem::remove(path);
}

TEST(CellFile, OptionalFieldsTakeTheDefaults) {
  expectSameCell(parseCellFile(minimal().dump(), kCellSource), defaultCellFile());
  json doc = minimal();
  doc["gripper"] = {{"max_opening", 0.08}};
  doc["tableware"] = {{"bowls", {{{"rim_radius", 0.1}}}}};
  const CellFile f = parseCellFile(doc.dump(), kCellSource);
  EXPECT_EQ(f.cell.gripper.max_opening, 0.08);
  EXPECT_EQ(f.cell.gripper.jaw_height, defaultCell().gripper.jaw_height);
  EXPECT_EQ(f.cell.tableware.bowls[0].rim_radius, 0.1);
  EXPECT_EQ(f.cell.tableware.bowls[0].base_radius, defaultCell().tableware.bowls[0].base_radius);
  EXPECT_EQ(f.cell.tableware.cups[0].rim_radius, defaultCell().tableware.cups[0].rim_radius);
}

TEST(CellFile, ThePosesSetTheHeightsThePlannerReads) {
  json doc = minimal();
  doc["camera"]["camera_to_table"]["translation"] = {0.0, 0.0, 0.9};
  doc["robot"]["base_in_table"]["translation"] = {0.01, -0.45, 0.0};
  const CellFile f = parseCellFile(doc.dump(), kCellSource);
  EXPECT_EQ(f.cell.camera_height, 0.9);
  EXPECT_EQ(f.cell.robot_base, (Vec2{0.01, -0.45}));
}

TEST(CellFile, ReadsAUnitQuaternion) {
  json doc = minimal();
  doc["camera"]["camera_to_table"].erase("rotation");
  doc["camera"]["camera_to_table"]["quaternion"] = {0.0, 1.0, 0.0, 0.0};  // half a turn about x
  const CellFile f = parseCellFile(doc.dump(), kCellSource);
  EXPECT_TRUE(f.camera_to_table.linear().isApprox(overheadCameraPose().linear(), 1e-12));
}

TEST(CellFile, RefusesAnotherFormatAndOtherVersions) {
  json doc = minimal();
  doc["format"] = "busboy-scene";
  EXPECT_EQ(messageOf(doc), "cell.json: format: expected \"busboy-cell\", got \"busboy-scene\"");
  doc = minimal();
  doc["version"] = 3;
  EXPECT_EQ(messageOf(doc),
            "cell.json: version: 3 is newer than this build reads (1 to 2); use a newer busboy");
  doc["version"] = 0;
  EXPECT_EQ(messageOf(doc), "cell.json: version: 0 is not a version this build reads (1 to 2)");
  doc["version"] = 1;  // a version 1 file (one cup, one bowl) reads as it did
  EXPECT_EQ(messageOf(doc), "(accepted)");
  doc["version"] = "1";
  EXPECT_THAT(messageOf(doc), HasSubstr("cell.json: version: missing or not a whole number"));
  EXPECT_THAT(messageOf(json::array()), HasSubstr("cell.json: (document): expected a JSON object"));
}

TEST(CellFile, NamesTheFileOfMalformedJson) {
  try {
    (void)parseCellFile("{\"format\": ", kCellSource);
    FAIL() << "accepted";
  } catch (const CellFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cell.json: malformed JSON at byte"));
  }
  EXPECT_THROW((void)readCellFile("/nowhere/cell.json"), CellFileError);
}

// Found by tests/fuzz/fuzz_cell_file: nlohmann::json throws out_of_range, not parse_error, for a
// number beyond a double's range (641e308), and it left parseCellFile as that.
TEST(CellFile, ANumberBeyondADoublesRangeIsMalformedJson) {
  const std::string text =
      "{\"format\": \"busboy-cell\", \"version\": 1,\n"
      " \"camera\": {\"intrinsics\": {\"width\": 1280, \"height\": 720, \"fx\": -3, \"fy\": 644.8, \"cx\": 641e308 "
      "\"ranslation\": [0, -0.z2, 0], \"rotation\": [\x7f"
      "[1, 0, 0], [0, 1, 0], [0, 0, 1]]}}}\n";
  try {
    (void)parseCellFile(text, kCellSource);
    FAIL() << "accepted";
  } catch (const CellFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cell.json: malformed JSON: "));
    EXPECT_THAT(e.what(), HasSubstr("number overflow parsing '641e308'"));
  }
}

TEST(CellFile, NamesTheFieldOfAWrongType) {
  json doc = minimal();
  doc["camera"]["intrinsics"]["fx"] = "large";
  EXPECT_EQ(messageOf(doc), "cell.json: camera.intrinsics.fx: expected a number, got \"large\"");
  doc = minimal();
  doc["camera"]["intrinsics"]["width"] = 12.5;
  EXPECT_EQ(messageOf(doc),
            "cell.json: camera.intrinsics.width: expected a whole number of pixels, got 12.5");
  doc = minimal();
  doc["bin"] = {{"centre", {0.6}}};
  EXPECT_EQ(messageOf(doc), "cell.json: bin.centre: expected [x, y] in metres, got [0.6]");
  doc = minimal();
  doc["robot"]["arm"] = 5;
  EXPECT_EQ(messageOf(doc), "cell.json: robot.arm: expected a string, got 5");
  doc = minimal();
  doc["gripper"] = 0.085;
  EXPECT_EQ(messageOf(doc), "cell.json: gripper: expected an object, got 0.085");
}

TEST(CellFile, RefusesMissingRequiredAndUnknownFields) {
  json doc = minimal();
  doc.erase("camera");
  EXPECT_EQ(messageOf(doc), "cell.json: camera: missing (an object)");
  doc = minimal();
  doc["camera"]["intrinsics"].erase("cy");
  EXPECT_EQ(messageOf(doc), "cell.json: camera.intrinsics.cy: missing (a number)");
  doc = minimal();
  doc["robot"]["base_in_table"].erase("rotation");
  EXPECT_THAT(messageOf(doc), HasSubstr("cell.json: robot.base_in_table: missing \"rotation\""));
  doc = minimal();
  doc["gripper"] = {{"max_openning", 0.08}};
  EXPECT_THAT(messageOf(doc),
              HasSubstr("cell.json: gripper.max_openning: unknown field (known: max_opening"));
}

TEST(CellFile, RefusesSizesThatAreNotPositive) {
  json doc = minimal();
  doc["camera"]["intrinsics"]["fx"] = -3;
  EXPECT_EQ(messageOf(doc), "cell.json: camera.intrinsics.fx: -3 must be positive");
  doc = minimal();
  doc["table"] = {{"size", {0.78, 0.0}}};
  EXPECT_EQ(messageOf(doc), "cell.json: table.size[1]: 0 must be positive");
  doc = minimal();
  doc["gripper"] = {{"jaw_height", -0.01}};
  EXPECT_EQ(messageOf(doc), "cell.json: gripper.jaw_height: -0.01 must be positive");
  doc = minimal();
  doc["tableware"] = {{"utensils", {{{"length", 0}}}}};
  EXPECT_EQ(messageOf(doc), "cell.json: tableware.utensils[0].length: 0 must be positive");
  doc = minimal();
  doc["robot"]["calibration"] = {{"residual_m", -0.001}};
  EXPECT_EQ(messageOf(doc), "cell.json: robot.calibration.residual_m: -0.001 must not be negative");
  doc = minimal();
  doc["camera"]["intrinsics"]["cx"] = 1280;
  EXPECT_EQ(messageOf(doc),
            "cell.json: camera.intrinsics.cx: 1280 is outside the image (0 to 1280)");
}

TEST(CellFile, RefusesDishesThatDoNotTaper) {
  json doc = minimal();
  doc["tableware"] = {{"cups", {{{"base_radius", 0.05}}}}};
  EXPECT_EQ(messageOf(doc),
            "cell.json: tableware.cups[0].base_radius: 0.05 must be smaller than the rim_radius "
            "0.045 (dishes taper towards the base)");
  doc["tableware"] = {{"bowls", {{{"wall", 0.06}}}}};
  EXPECT_EQ(messageOf(doc),
            "cell.json: tableware.bowls[0].wall: 0.06 must be smaller than the base_radius 0.05");
  // A second model has no defaults to fall back on.
  doc["tableware"] = {{"bowls", json::array({{{"name", "soup"}}, {{"name", "cereal"}}})}};
  EXPECT_EQ(messageOf(doc), "cell.json: tableware.bowls[1].rim_radius: missing (a number)");
}

TEST(CellFile, ACatalogueListsSeveralModelsAndTheirNesting) {
  json doc = minimal();
  const json espresso{{"name", "espresso"},
                      {"rim_radius", 0.032},
                      {"base_radius", 0.022},
                      {"height", 0.06},
                      {"wall", 0.0025}};
  const json plate{{"name", "plate"},
                   {"rim_radius", 0.1},
                   {"base_radius", 0.07},
                   {"height", 0.03},
                   {"wall", 0.003}};
  doc["tableware"] = {
      {"cups", json::array({json::object(), espresso})},
      {"bowls", json::array({json::object(), plate})},
      {"nesting", json::array({{{"above", "espresso"}, {"below", "cup"}, {"rise", 0.035}}})}};
  const CellFile f = parseCellFile(doc.dump(), "cell.json");
  const TablewareDimensions& w = f.cell.tableware;
  ASSERT_EQ(w.cups.size(), 2u);
  EXPECT_EQ(w.cups[0], defaultCell().tableware.cups[0]);  // the design's cup, named "cup"
  EXPECT_EQ(w.cups[1], (DishDimensions{0.032, 0.022, 0.06, 0.0025, "espresso"}));
  EXPECT_EQ(w.bowls[1].name, "plate");
  EXPECT_EQ(w.nesting, (std::vector<NestingRise>{{"espresso", "cup", 0.035}}));
  EXPECT_EQ(findDishModel("plate", w), (DishModel{Kind::Bowl, 1}));

  json bad = doc;
  bad["tableware"]["cups"][1]["name"] = "bowl";
  EXPECT_EQ(messageOf(bad),
            "cell.json: tableware.bowls[0].name: \"bowl\" names two dish models; names are unique");
  bad = doc;
  bad["tableware"]["nesting"][0]["below"] = "saucer";
  EXPECT_EQ(
      messageOf(bad),
      "cell.json: tableware.nesting[0].below: \"saucer\" is not a cup or bowl of the catalogue");
  bad = doc;
  bad["tableware"]["nesting"][0]["rise"] = 0.2;
  EXPECT_EQ(
      messageOf(bad),
      "cell.json: tableware.nesting[0].rise: 0.2 must be from 0 to the height of the cup, 0.09");
  bad = doc;
  bad["tableware"]["cups"] = json::array();
  EXPECT_EQ(messageOf(bad),
            "cell.json: tableware.cups: expected a list of one or more models, got []");
}

TEST(CellFile, RefusesRotationsThatAreNotRotations) {
  json doc = minimal();
  doc["camera"]["camera_to_table"]["rotation"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1.1}};
  EXPECT_EQ(messageOf(doc),
            "cell.json: camera.camera_to_table.rotation: [[1,0,0],[0,1,0],[0,0,1.1]] is not a "
            "rotation (its rows are not orthonormal: R^T R differs from I by 0.21)");
  doc["camera"]["camera_to_table"]["rotation"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
  EXPECT_EQ(messageOf(doc),
            "cell.json: camera.camera_to_table.rotation: [[1,0,0],[0,1,0],[0,0,-1]] is not a "
            "rotation (det -1: a reflection)");
  doc = minimal();
  doc["robot"]["base_in_table"].erase("rotation");
  doc["robot"]["base_in_table"]["quaternion"] = {1.0, 0.0, 0.0, 0.1};
  EXPECT_THAT(
      messageOf(doc),
      HasSubstr("cell.json: robot.base_in_table.quaternion: [1.0,0.0,0.0,0.1] is not a unit "
                "quaternion (its norm is 1.00499)"));
  doc["robot"]["base_in_table"]["rotation"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_EQ(messageOf(doc),
            "cell.json: robot.base_in_table: give \"rotation\" or \"quaternion\", not both");
}

TEST(CellFile, RefusesACameraThatCannotSeeTheTable) {
  json doc = minimal();
  doc["camera"]["camera_to_table"]["rotation"] =
      json::array({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});  // looks up
  EXPECT_EQ(messageOf(doc),
            "cell.json: camera.camera_to_table: the table's centre is behind the camera (it looks "
            "away from the table): the camera cannot see the table");
  doc = minimal();
  doc["camera"]["camera_to_table"]["translation"] = {2.0, 0.0,
                                                     0.83};  // 2 m to the side, looking down
  EXPECT_EQ(messageOf(doc),
            "cell.json: camera.camera_to_table: the table's centre projects to pixel (-913, 361), "
            "outside the 1280x720 image: the camera cannot see the table");
  doc = minimal();
  doc["camera"]["camera_to_table"]["translation"] = {0.0, 0.0, -0.83};
  EXPECT_EQ(messageOf(doc),
            "cell.json: camera.camera_to_table.translation: [0, 0, -0.83] is not above the table "
            "(z must be positive): the camera cannot see the table");
}

TEST(CellFile, RefusesABinOnTheTableAndABaseOnTheTable) {
  json doc = minimal();
  doc["bin"] = {{"centre", {0.45, -0.2}}};
  EXPECT_EQ(
      messageOf(doc),
      "cell.json: bin.centre: [0.45, -0.2] puts the bin's 0.3 x 0.3 m opening over the table; "
      "the bin stands beside the table");
  doc = minimal();
  doc["robot"]["base_in_table"]["translation"] = {0.0, -0.2, 0.0};
  EXPECT_EQ(messageOf(doc),
            "cell.json: robot.base_in_table.translation: [0, -0.2, 0] is on the table (|x| < 0.39 "
            "and |y| < 0.305); the base stands off the table");
  doc = minimal();
  doc["robot"]["arm"] = "ur10";
  EXPECT_EQ(messageOf(doc),
            "cell.json: robot.arm: \"ur10\" is not an arm busboy knows (ur5 or ur5e)");
}

TEST(CellFile, TheWriterRefusesAnInvalidCell) {
  CellFile f = defaultCellFile();
  f.intrinsics.fy = 0.0;
  try {
    writeCellFile("/tmp/never-written.json", f);
    FAIL() << "written";
  } catch (const CellFileError& e) {
    EXPECT_STREQ(e.what(), "/tmp/never-written.json: camera.intrinsics.fy: 0 must be positive");
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/never-written.json"));
}

}  // namespace
}  // namespace busboy
