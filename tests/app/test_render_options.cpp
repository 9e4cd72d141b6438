// busboy-render's command line: every option read, and the message for each bad line.
#include <gtest/gtest.h>

#include "bad_line.h"
#include "cell_file_lines.h"
#include "render/render_options.h"

namespace busboy {
namespace {

using test::BadLine;

TEST(RenderOptions, ReadsEveryOption) {
  const RenderParse parsed = parseRenderOptions(
      {"--tier",    "1",       "--seed",      "3",           "--view",
       "overview",  "--out",   "o.png",       "--joints",    "0,-1.5,1.5,0,1.57,0",
       "--gripper", "0.05",    "--noise",     "off",         "--arm",
       "ur5e",      "--urdf",  "c.urdf",      "--mesh-path", "m",
       "--size",    "640x360", "--show-plan", "stack",       "--bench",
       "5"});
  ASSERT_EQ(parsed.error, "");
  const RenderOptions& o = parsed.options;
  EXPECT_EQ(o.tier, Tier::One);
  EXPECT_EQ(o.seed, 3u);
  EXPECT_EQ(o.view, "overview");
  EXPECT_EQ(o.out, "o.png");
  ASSERT_TRUE(o.joints);
  EXPECT_EQ((*o.joints)[1], -1.5);
  EXPECT_EQ(o.gripper_width, 0.05);
  EXPECT_FALSE(o.noise);
  EXPECT_EQ(o.arm, "ur5e");
  EXPECT_EQ(o.urdf_file, "c.urdf");
  EXPECT_EQ(o.mesh_paths, (std::vector<std::string>{"m"}));
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.height, 360);
  EXPECT_EQ(o.show_plan, "stack");
  EXPECT_EQ(o.bench_frames, 5);
  EXPECT_EQ(parseRenderOptions({"--bench", "3"}).error, "");  // benchmarking writes nothing
  EXPECT_TRUE(parseRenderOptions({"-h"}).options.help);
}

class RenderOptionsRejects : public ::testing::TestWithParam<BadLine> {};

TEST_P(RenderOptionsRejects, WithTheMessage) {
  EXPECT_EQ(parseRenderOptions(GetParam().args).error, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, RenderOptionsRejects,
    ::testing::Values(
        BadLine{{"--tier", "1"}, "--out is required (see --help)"},
        BadLine{{"--view", "side", "--out", "x"},
                "--view: expected camera or overview, got 'side'"},
        BadLine{{"--joints", "1,2,3", "--out", "x"},
                "--joints: expected six angles in radians, got '1,2,3'"},
        BadLine{{"--joints", "1,2,3,4,5,6,7", "--out", "x"},
                "--joints: expected six angles in radians, got '1,2,3,4,5,6,7'"},
        BadLine{{"--tier", "3", "--out", "x"},
                "--tier: unknown tier '3' (expected 0-cups, 0-bowls, 0-utensils, 1 or 2)"},
        BadLine{{"--gripper", "0.1", "--out", "x"},
                "--gripper: expected an opening from 0 to 0.085 m, got '0.1'"},
        BadLine{{"--size", "640", "--out", "x"},
                "--size: expected WxH between 16 and 8192, got '640'"},
        BadLine{{"--size", "8x8", "--out", "x"},
                "--size: expected WxH between 16 and 8192, got '8x8'"},
        BadLine{{"--show-plan", "consolidate", "--out", "x"},
                "--show-plan: expected random, pull or stack, got 'consolidate'"},
        BadLine{{"--bench", "0"}, "--bench: expected a number of frames, got '0'"},
        BadLine{{"--seed", "x", "--out", "o"},
                "--seed: expected a non-negative whole number, got 'x'"},
        BadLine{{"--out"}, "--out needs a value (see --help)"},
        BadLine{{"--out", "a", "--out", "b"}, "--out: given more than once ('a', then 'b')"},
        BadLine{{"--fast", "x", "--out", "o"}, "unknown argument '--fast' (see --help)"}));

TEST(RenderOptions, ReadsTheCellFileAtStartUp) {
  const std::string good = test::writeCellFile("render-cell.json", [](nlohmann::json& doc) {
    doc["robot"]["arm"] = "ur5e";
    doc["camera"]["camera_to_table"]["translation"] = {0.01, 0.0, 0.9};
  });
  const RenderParse parsed = parseRenderOptions({"--cell", good, "--out", "x"});
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.options.cell_file, good);
  const cli::ToolCell cell = cli::loadToolCell(parsed.options.cell_file, parsed.options.arm);
  EXPECT_EQ(cell.file.arm, "ur5e");
  EXPECT_EQ(cell.file.camera_to_table.translation().z(), 0.9);
  EXPECT_EQ(cell.file.cell.camera_height, 0.9);
  // Without --cell, the design's cell with the line's arm.
  EXPECT_EQ(cli::loadToolCell(std::nullopt, "ur5e").file.arm, "ur5e");
  EXPECT_FALSE(cli::loadToolCell(std::nullopt).path);

  const std::string bad = test::badCellFile();
  const RenderParse with_bad = parseRenderOptions({"--cell", bad, "--out", "x"});
  ASSERT_EQ(with_bad.error, "");  // read at start-up, not while parsing
  EXPECT_EQ(test::startUpMessage(with_bad.options.cell_file), test::badCellMessage(bad));
  EXPECT_EQ(parseRenderOptions({"--cell", good, "--arm", "ur5", "--out", "x"}).error,
            "--arm and --cell: the cell file names the arm (robot.arm); give one of them");
  EXPECT_EQ(parseRenderOptions({"--out", "x", "--cell"}).error,
            "--cell needs a value (see --help)");
  EXPECT_NE(renderHelpText().find("--cell FILE"), std::string::npos);
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

// The arm stands where the file says, and the twin's links follow it: the URDF's flange is the
// model's at every joint angle.
TEST(RenderOptions, TheCellFilePlacesTheArm) {
  const std::string path = test::writeCellFile("placed-cell.json", [](nlohmann::json& doc) {
    doc["robot"]["base_in_table"] = {{"translation", {0.03, -0.46, 0.01}},
                                     {"quaternion", {0.9998, 0.0, 0.0, 0.0199987}}};
    doc["robot"]["tcp_offset"] = 0.18;
  });
  const cli::ToolCell cell = cli::loadToolCell(path);
  UrdfRobot robot = loadCellRobot(cell.file.arm);
  cli::placeRobot(robot, cell);
  EXPECT_TRUE(robot.model.baseInTable().isApprox(cell.file.base_in_table, 1e-12));
  EXPECT_EQ(robot.model.toolOffset(), 0.18);
  const JointVector q{0.3, -1.2, 1.4, -0.5, 1.2, 0.4};
  const auto links = linkPoses(robot, armJointValues(q));
  ASSERT_TRUE(links.contains("flange"));
  EXPECT_TRUE(links.at("flange").isApprox(flangePose(robot.model, q), 1e-9));
  // Without a file the robot stays where its URDF puts it.
  UrdfRobot unmoved = loadCellRobot("ur5e");
  cli::placeRobot(unmoved, cli::loadToolCell(std::nullopt, "ur5e"));
  EXPECT_NEAR(unmoved.model.baseInTable().translation().y(), -0.44, 1e-12);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace busboy
