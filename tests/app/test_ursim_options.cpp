// busboy-ursim's command line: every option read, loopback and the standard ports by default,
// and the message for each bad line.
#include <gtest/gtest.h>

#include "cell_file_lines.h"
#include "ursim/ursim_options.h"

namespace busboy {
namespace {

TEST(UrsimOptions, DefaultsAreLoopbackOnTheControllersPorts) {
  const UrsimParse parsed = parseUrsimOptions({});
  ASSERT_EQ(parsed.error, "");
  const UrsimOptions& e = parsed.options.emulator;
  EXPECT_EQ(e.address, "127.0.0.1");
  EXPECT_EQ(e.ports.rtde, 30004);
  EXPECT_EQ(e.ports.primary, 30001);
  EXPECT_EQ(e.ports.secondary, 30002);
  EXPECT_EQ(e.ports.dashboard, 29999);
  EXPECT_EQ(e.ports.gripper, 63352);
  EXPECT_EQ(e.controller.time_scale, 1.0);
  EXPECT_FALSE(e.controller.powered);
  EXPECT_TRUE(e.controller.perturb_calibration);
  EXPECT_FALSE(parsed.options.duration_s);
}

TEST(UrsimOptions, VersionIsAskedFor) {
  const UrsimParse p = parseUrsimOptions({"--version", "--bind", "localhost"});
  EXPECT_EQ(p.error, "");
  EXPECT_TRUE(p.options.version);
}

TEST(UrsimOptions, ReadsEveryOption) {
  const UrsimParse parsed = parseUrsimOptions({"--bind",
                                               "10.0.0.5",
                                               "--rtde-port",
                                               "40004",
                                               "--dashboard-port",
                                               "0",
                                               "--arm",
                                               "ur5e",
                                               "--time-scale",
                                               "4",
                                               "--powered",
                                               "--nominal-calibration",
                                               "--modbus-pty",
                                               "--duration",
                                               "30",
                                               "--ports-file",
                                               "p.json",
                                               "--protective-stop-move",
                                               "3",
                                               "--emergency-stop-at",
                                               "12.5",
                                               "--drop-connection-at",
                                               "20",
                                               "--gripper-fault-at",
                                               "8",
                                               "--latency",
                                               "40"});
  ASSERT_EQ(parsed.error, "");
  const UrsimOptions& e = parsed.options.emulator;
  EXPECT_EQ(e.address, "10.0.0.5");
  EXPECT_EQ(e.ports.rtde, 40004);
  EXPECT_EQ(e.ports.dashboard, 0);
  EXPECT_EQ(e.controller.arm, "ur5e");
  EXPECT_EQ(e.controller.time_scale, 4.0);
  EXPECT_TRUE(e.controller.powered);
  EXPECT_FALSE(e.controller.perturb_calibration);
  EXPECT_TRUE(e.modbus_pty);
  EXPECT_EQ(parsed.options.duration_s, 30.0);
  EXPECT_EQ(parsed.options.ports_file, "p.json");
  EXPECT_EQ(e.faults.protective_stop_move, 3);
  EXPECT_EQ(e.faults.emergency_stop_at, 12.5);
  EXPECT_EQ(e.faults.drop_connection_at, 20.0);
  EXPECT_EQ(e.faults.gripper_fault_at, 8.0);
  EXPECT_EQ(e.faults.latency.count(), 40);
}

TEST(UrsimOptions, FreePortsTakesAFreeOneForEach) {
  const UrsimParse parsed = parseUrsimOptions({"--free-ports"});
  ASSERT_EQ(parsed.error, "");
  const UrPorts& p = parsed.options.emulator.ports;
  EXPECT_EQ(p.rtde + p.primary + p.secondary + p.dashboard + p.gripper, 0);
}

TEST(UrsimOptions, BadLinesSayWhatIsWrong) {
  EXPECT_EQ(parseUrsimOptions({"--bind", "localhost"}).error,
            "--bind: expected a dotted IPv4 address such as 127.0.0.1, got 'localhost'");
  EXPECT_NE(parseUrsimOptions({"--rtde-port", "70000"}).error.find("--rtde-port"),
            std::string::npos);
  EXPECT_NE(parseUrsimOptions({"--arm", "ur10"}).error.find("ur10"), std::string::npos);
  EXPECT_NE(parseUrsimOptions({"--time-scale", "0"}).error.find("--time-scale"), std::string::npos);
  EXPECT_EQ(parseUrsimOptions({"--fast"}).error, "unknown argument '--fast' (see --help)");
  EXPECT_TRUE(parseUrsimOptions({"--help"}).options.help);
}

TEST(UrsimOptions, ReadsTheCellFileAtStartUp) {
  const std::string good = test::writeCellFile(
      "ursim-cell.json", [](nlohmann::json& doc) { doc["robot"]["arm"] = "ur5e"; });
  const UrsimParse parsed = parseUrsimOptions({"--cell", good});
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.options.cell_file, good);
  EXPECT_EQ(cli::loadToolCell(parsed.options.cell_file).file.arm, "ur5e");
  const std::string bad = test::badCellFile();
  EXPECT_EQ(test::startUpMessage(parseUrsimOptions({"--cell", bad}).options.cell_file),
            test::badCellMessage(bad));
  EXPECT_EQ(parseUrsimOptions({"--cell", good, "--arm", "ur5"}).error,
            "--arm and --cell: the cell file names the arm (robot.arm); give one of them");
  EXPECT_NE(ursimHelpText().find("--cell FILE"), std::string::npos);
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace busboy
