// busboy's command line: sensible defaults, every bad value refused with a message that names
// the option and what it takes.
#include "console_options.h"

#include <gtest/gtest.h>
#include <QCoreApplication>

namespace busboy {
namespace {

ConsoleParse parse(QStringList args) {
  static int argc = 1;
  static char name[] = "busboy";
  static char* argv[] = {name, nullptr};
  static QCoreApplication app(argc, argv);  // the help text needs one
  args.prepend("busboy");
  return parseConsoleOptions(args);
}

TEST(ConsoleOptions, DefaultsAreAStepRunOfConsolidateOnTier2) {
  const ConsoleParse p = parse({});
  ASSERT_FALSE(p.error.has_value());
  EXPECT_EQ(p.options.policy, "consolidate");
  EXPECT_EQ(p.options.tier, Tier::Two);
  EXPECT_EQ(p.options.mode, RunMode::Step);
  EXPECT_DOUBLE_EQ(p.options.pace, 1.0);
  EXPECT_FALSE(p.options.run);
  EXPECT_TRUE(p.help_text.contains("--offscreen"));
}

TEST(ConsoleOptions, TheDoneWhenLineReadsAsWritten) {
  const ConsoleParse p = parse({"--offscreen", "--policy", "consolidate", "--tier", "2", "--seed",
                                "3", "--mode", "auto", "--run", "--quit-when-done", "--screenshot",
                                "shot.png", "--db", "x.sqlite", "--speed", "0.5"});
  ASSERT_FALSE(p.error.has_value()) << p.error->toStdString();
  EXPECT_TRUE(p.options.offscreen);
  EXPECT_EQ(p.options.seed, 3u);
  EXPECT_EQ(p.options.mode, RunMode::Auto);
  EXPECT_TRUE(p.options.quit_when_done);
  EXPECT_EQ(p.options.screenshot, QString("shot.png"));
  EXPECT_EQ(p.options.db, QString("x.sqlite"));
  EXPECT_DOUBLE_EQ(p.options.speed, 0.5);
  const ConsoleParse r =
      parse({"--replay", "12", "--replay-step", "3", "--screenshot", "r.png", "--quit-when-done"});
  ASSERT_FALSE(r.error) << r.error->toStdString();
  EXPECT_EQ(r.options.replay, 12);
  EXPECT_EQ(r.options.replay_step, 3);
}

TEST(ConsoleOptions, BadValuesAreNamed) {
  const auto error = [](QStringList args) {
    const ConsoleParse p = parse(std::move(args));
    return p.error ? p.error->toStdString() : std::string("(accepted)");
  };
  EXPECT_EQ(error({"--policy", "greedy"}),
            "--policy: unknown policy 'greedy' (random, pull, stack, consolidate)");
  EXPECT_EQ(error({"--tier", "3"}), "--tier: unknown tier '3' (0-cups, 0-bowls, 0-utensils, 1, 2)");
  EXPECT_EQ(error({"--tier", "banquet"}),
            "--tier: unknown tier 'banquet' (0-cups, 0-bowls, 0-utensils, 1, 2)");
  EXPECT_EQ(error({"--seed", "-1"}), "--seed: '-1' is not a whole number of 0 or more");
  EXPECT_EQ(error({"--mode", "fast"}), "--mode: 'fast' is not step, approve or auto");
  EXPECT_EQ(error({"--speed", "0"}), "--speed: '0' is not a number in (0, 1]");
  EXPECT_EQ(error({"--speed", "1.5"}), "--speed: '1.5' is not a number in (0, 1]");
  EXPECT_EQ(error({"--pace", "x"}), "--pace: 'x' is not a number in [0, 100]");
  EXPECT_EQ(error({"--noise", "maybe"}), "--noise: 'maybe' is not on or off");
  EXPECT_EQ(error({"--scene", "a.json", "--tier", "1"}),
            "--scene and --tier choose the table both; give one");
  EXPECT_EQ(
      error({"--quit-when-done", "--mode", "auto"}),
      "--quit-when-done needs --run (there would be no run to wait for) or --replay with --screenshot");
  EXPECT_EQ(error({"--run", "--quit-when-done"}),
            "--quit-when-done needs --mode auto (nobody would press Next)");
  EXPECT_EQ(error({"--db", "a", "--no-db"}), "--db and --no-db contradict each other");
  EXPECT_EQ(error({"--replay", "0"}), "--replay: '0' is not a run id (a whole number from 1)");
  EXPECT_EQ(error({"--replay", "3", "--run"}),
            "--replay and --run contradict each other: a replay sends nothing to the cell");
  EXPECT_EQ(error({"--replay", "3", "--no-db"}),
            "--replay needs the run log; it contradicts --no-db");
  EXPECT_EQ(error({"--replay-step", "2"}), "--replay-step needs --replay");
  EXPECT_EQ(error({"--replay", "3", "--replay-step", "0"}),
            "--replay-step: '0' is not an action number (from 1)");
  EXPECT_EQ(error({"--replay", "3", "--quit-when-done"}),
            "--quit-when-done with --replay needs --screenshot");
  EXPECT_EQ(error({"extra"}), "unexpected argument 'extra' (see --help)");
  EXPECT_NE(error({"--frobnicate"}).find("frobnicate"), std::string::npos);
}

TEST(ConsoleOptions, ARobotStartsSlowOnTheControllersPorts) {
  const ConsoleParse p = parse({"--robot", "192.168.1.10"});
  ASSERT_FALSE(p.error.has_value()) << p.error->toStdString();
  EXPECT_EQ(p.options.robot, std::string("192.168.1.10"));
  EXPECT_DOUBLE_EQ(p.options.speed, 0.3);  // until the operator raises it
  EXPECT_EQ(p.options.rtde_port, 30004);
  EXPECT_EQ(p.options.secondary_port, 30002);
  EXPECT_EQ(p.options.dashboard_port, 29999);
  EXPECT_EQ(p.options.gripper_port, 63352);
  EXPECT_FALSE(p.options.gripper_serial.has_value());
  const ConsoleParse raised = parse({"--robot", "127.0.0.1", "--speed", "1", "--rtde-port", "40004",
                                     "--gripper-serial", "/dev/ttyUSB0"});
  ASSERT_FALSE(raised.error.has_value()) << raised.error->toStdString();
  EXPECT_DOUBLE_EQ(raised.options.speed, 1.0);
  EXPECT_EQ(raised.options.rtde_port, 40004);
  EXPECT_EQ(raised.options.gripper_serial, std::string("/dev/ttyUSB0"));
  EXPECT_DOUBLE_EQ(parse({}).options.speed, 1.0);  // the simulated cell
}

TEST(ConsoleOptions, BadRobotLinesSayWhatIsWrong) {
  const auto error = [](QStringList args) {
    const ConsoleParse p = parse(std::move(args));
    return p.error ? p.error->toStdString() : std::string("(no error)");
  };
  EXPECT_EQ(error({"--robot", "ur5.local"}),
            "--robot: 'ur5.local' is not a dotted IPv4 address such as 192.168.1.10");
  EXPECT_EQ(error({"--robot", "10.0.0.300"}),
            "--robot: '10.0.0.300' is not a dotted IPv4 address such as 192.168.1.10");
  EXPECT_EQ(error({"--rtde-port", "40004"}), "--rtde-port needs --robot");
  EXPECT_EQ(error({"--robot", "127.0.0.1", "--dashboard-port", "0"}),
            "--dashboard-port: '0' is not a port from 1 to 65535");
  EXPECT_EQ(error({"--gripper-serial", "/dev/ttyUSB0"}), "--gripper-serial needs --robot");
  EXPECT_EQ(
      error({"--robot", "127.0.0.1", "--gripper-serial", "/dev/ttyUSB0", "--gripper-port", "1"}),
      "--gripper-serial and --gripper-port choose the gripper's link both; give one");
}

TEST(ConsoleOptions, RecordAndPlayBack) {
  const ConsoleParse p = parse({"--record", "recs", "--camera", "recording:recs/run-1"});
  ASSERT_FALSE(p.error.has_value()) << p.error->toStdString();
  EXPECT_EQ(p.options.record_dir, QString("recs"));
  EXPECT_EQ(p.options.playback, QString("recs/run-1"));
  EXPECT_FALSE(parse({"--camera", "twin"}).options.playback.has_value());
  const auto error = [](QStringList args) {
    const ConsoleParse r = parse(std::move(args));
    return r.error ? r.error->toStdString() : std::string("(no error)");
  };
  EXPECT_EQ(error({"--camera", "d455"}),
            "--camera: 'd455' is not twin, recording:FOLDER or realsense[:SERIAL]");
  EXPECT_EQ(error({"--camera", "recording:"}),
            "--camera: 'recording:' is not twin, recording:FOLDER or realsense[:SERIAL]");
  EXPECT_EQ(error({"--camera", "realsense"}),
            "--camera realsense: the live camera looks at a real cell; it needs --robot");
  EXPECT_EQ(error({"--robot", "127.0.0.1", "--camera", "recording:r"}),
            "--camera recording: plays a recording on the simulated cell; it contradicts --robot");
}

TEST(ConsoleOptions, TheLiveRealsenseGoesWithARobot) {
  const ConsoleParse first = parse({"--robot", "127.0.0.1", "--camera", "realsense"});
  ASSERT_FALSE(first.error.has_value()) << first.error->toStdString();
  EXPECT_EQ(first.options.realsense, std::string());
  const ConsoleParse serial = parse({"--robot", "127.0.0.1", "--camera", "realsense:213622070123"});
  ASSERT_FALSE(serial.error.has_value()) << serial.error->toStdString();
  EXPECT_EQ(serial.options.realsense, std::string("213622070123"));
  EXPECT_FALSE(parse({"--robot", "127.0.0.1"}).options.realsense.has_value());
}

}  // namespace
}  // namespace busboy
