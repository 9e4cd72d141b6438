#include "console_options.h"

#include <QCommandLineParser>

#include "planning/policy.h"

namespace busboy {
namespace {

std::optional<double> number(const QString& text, double low, double high, bool low_open) {
  bool ok = false;
  const double v = text.toDouble(&ok);
  if (!ok || v > high || v < low || (low_open && v == low)) return std::nullopt;
  return v;
}

}  // namespace

ConsoleParse parseConsoleOptions(const QStringList& arguments) {
  ConsoleParse out;
  QCommandLineParser p;
  p.setApplicationDescription(
      "busboy: the operator console of a UR5 cell that clears cups, bowls and utensils off a table.\n"
      "It shows the camera with what was detected, the cell in 3D, the policy's plan, and drives\n"
      "the run step by step, with approval, or alone; every run is logged. It runs on the simulated\n"
      "cell (the twin plays arm, gripper and camera).\n\n"
      "Example, with no display at all:\n"
      "  busboy --offscreen --policy consolidate --tier 2 --seed 3 --mode auto --run --quit-when-done --screenshot shot.png");
  p.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
  const QCommandLineOption help({"h", "help"}, "Print this help and exit.");
  const QCommandLineOption version(
      "version", "Print the version, the git revision and the resources' folder, and exit.");
  const QCommandLineOption offscreen(
      "offscreen",
      "Run the whole console with no display and no X server (Qt's offscreen platform).");
  const QCommandLineOption policy(
      "policy", "The policy: random, pull, stack or consolidate (default consolidate).", "P");
  const QCommandLineOption tier(
      "tier", "Generate the table of this tier: 0-cups, 0-bowls, 0-utensils, 1 or 2 (default 2).",
      "T");
  const QCommandLineOption seed(
      "seed", "Seed of the table and the run, as busboy-eval's --seed (default 1).", "S");
  const QCommandLineOption scene(
      "scene", "Put the table of this scene file in front of the cell instead.", "FILE");
  const QCommandLineOption cell(
      "cell",
      "The cell file (docs/cell-file.md; default: the design's cell): the table, bin, gripper and tableware sizes, the arm, where its base stands and its tool offset, the camera's height. A file that is refused is named with its field and value (exit 2).",
      "FILE");
  const QCommandLineOption mode(
      "mode", "step (Next before each action, default), approve (Approve or Skip each) or auto.",
      "M");
  const QCommandLineOption speed(
      "speed", "The arm's speed as a fraction of the planned one, in (0, 1] (default 1).", "F");
  const QCommandLineOption pace(
      "pace",
      "Wall seconds per simulated second of arm motion: 1 is real time (default), 0 as fast as possible.",
      "F");
  const QCommandLineOption bin_delay(
      "bin-delay", "Extra seconds each way to the bin on every trip (default 0).", "S");
  const QCommandLineOption drop_penalty(
      "drop-penalty", "Consolidate's price of a dropped item in seconds (default 60).", "S");
  const QCommandLineOption noise(
      "noise", "Outcome and camera noise of the simulated cell: on (default) or off.", "on|off");
  const QCommandLineOption run("run", "Start the run at once.");
  const QCommandLineOption quit(
      "quit-when-done",
      "Quit when the run ends, printing its metrics (exit 0 when it ends done, 1 otherwise); with --replay, once the screenshot is written.");
  const QCommandLineOption db(
      "db", "The run log (SQLite); default: runs.sqlite in the user's data folder.", "FILE");
  const QCommandLineOption no_db("no-db", "Log no runs.");
  const QCommandLineOption screenshot(
      "screenshot",
      "Write a PNG of the main window when the run ends; in Step or Approve mode once the first action is on offer; with no --run once the table is shown.",
      "FILE");
  const QCommandLineOption replay(
      "replay",
      "Open the replay of logged run RUN of the run log (see the History dock for the ids); nothing is sent to the cell. With --screenshot, the PNG shows the replayed action.",
      "RUN");
  const QCommandLineOption replay_step(
      "replay-step", "With --replay: the action to show first, from 1 (default 1).", "N");
  const QCommandLineOption reset_layout(
      "reset-layout", "Forget the saved window layout and start with the default one.");
  const QCommandLineOption dark("dark", "Start with the dark theme.");
  const QCommandLineOption record(
      "record",
      "Record every run's frames into a new folder in DIR (run-<UTC time>, the frame-folder format with an index), to play back with --camera recording:FOLDER or read with busboy-detect.",
      "DIR");
  const QCommandLineOption camera(
      "camera",
      "Where the table is seen (SOURCE): twin (the twin's D455, default), recording:FOLDER (a recording played back from its first frame; give the table it was made on, e.g. the same --tier and --seed) or, with --robot, realsense[:SERIAL] (the live D455 through librealsense2, posed by --cell's calibration; only in a build that found librealsense2).",
      "SOURCE");
  const QCommandLineOption robot(
      "robot",
      "Drive the UR controller at this IPv4 address (a real UR5 with its Robotiq 2F-85, or busboy-ursim at 127.0.0.1) instead of the simulated arm; the table is still the twin's. The speed then starts at 0.3 unless --speed says otherwise.",
      "HOST");
  const QCommandLineOption rtde_port(
      "rtde-port", "With --robot: the controller's RTDE port (default 30004).", "N");
  const QCommandLineOption secondary_port(
      "secondary-port", "With --robot: its secondary interface's port (default 30002).", "N");
  const QCommandLineOption dashboard_port(
      "dashboard-port", "With --robot: its dashboard server's port (default 29999).", "N");
  const QCommandLineOption gripper_port(
      "gripper-port", "With --robot: the gripper URCap's socket port (default 63352).", "N");
  const QCommandLineOption gripper_serial(
      "gripper-serial",
      "With --robot: drive the gripper over Modbus RTU on this serial device (a USB-RS485 adapter, e.g. /dev/ttyUSB0) instead of the URCap's socket.",
      "DEVICE");
  for (const QCommandLineOption& o :
       {help,          version,      offscreen,      policy,         tier,
        seed,          scene,        cell,           mode,           speed,
        pace,          bin_delay,    drop_penalty,   noise,          run,
        quit,          db,           no_db,          screenshot,     replay,
        replay_step,   reset_layout, dark,           record,         camera,
        robot,         rtde_port,    secondary_port, dashboard_port, gripper_port,
        gripper_serial}) {
    p.addOption(o);
  }
  out.help_text = p.helpText();
  if (!p.parse(arguments)) {
    out.error = p.errorText();
    return out;
  }
  if (!p.positionalArguments().isEmpty()) {
    out.error = "unexpected argument '" + p.positionalArguments().front() + "' (see --help)";
    return out;
  }
  out.help = p.isSet(help);
  out.version = p.isSet(version);
  ConsoleOptions& o = out.options;
  const auto fail = [&](QString why) {
    out.error = std::move(why);
    return out;
  };
  o.offscreen = p.isSet(offscreen);
  if (p.isSet(policy)) {
    o.policy = p.value(policy).toStdString();
    bool known = false;
    for (const std::string_view n : policyNames()) known = known || n == o.policy;
    if (!known)
      return fail("--policy: unknown policy '" + p.value(policy) +
                  "' (random, pull, stack, consolidate)");
  }
  if (p.isSet(tier)) {
    const std::optional<Tier> t = parseTier(p.value(tier).toStdString());
    if (!t || *t == Tier::Banquet)
      return fail("--tier: unknown tier '" + p.value(tier) +
                  "' (0-cups, 0-bowls, 0-utensils, 1, 2)");
    o.tier = *t;
  }
  if (p.isSet(seed)) {
    bool ok = false;
    o.seed = p.value(seed).toULongLong(&ok);
    if (!ok) return fail("--seed: '" + p.value(seed) + "' is not a whole number of 0 or more");
  }
  if (p.isSet(scene)) {
    if (p.isSet(tier)) return fail("--scene and --tier choose the table both; give one");
    o.scene_file = p.value(scene);
  }
  if (p.isSet(cell)) o.cell_file = p.value(cell);
  if (p.isSet(mode)) {
    const std::optional<RunMode> m = parseRunMode(p.value(mode).toStdString());
    if (!m) return fail("--mode: '" + p.value(mode) + "' is not step, approve or auto");
    o.mode = *m;
  }
  const auto read = [&](const QCommandLineOption& option, double& into, double low, double high,
                        bool low_open, const char* range) {
    if (!p.isSet(option)) return true;
    const std::optional<double> v = number(p.value(option), low, high, low_open);
    if (!v) {
      out.error =
          "--" + option.names().front() + ": '" + p.value(option) + "' is not a number " + range;
      return false;
    }
    into = *v;
    return true;
  };
  if (!read(speed, o.speed, 0.0, 1.0, true, "in (0, 1]") ||
      !read(pace, o.pace, 0.0, 100.0, false, "in [0, 100]") ||
      !read(bin_delay, o.bin_delay_s, 0.0, 3600.0, false, "of seconds in [0, 3600]") ||
      !read(drop_penalty, o.drop_penalty_s, 0.0, 3600.0, false, "of seconds in [0, 3600]")) {
    return out;
  }
  if (p.isSet(noise)) {
    if (p.value(noise) != "on" && p.value(noise) != "off")
      return fail("--noise: '" + p.value(noise) + "' is not on or off");
    o.noise = p.value(noise) == "on";
  }
  o.run = p.isSet(run);
  o.quit_when_done = p.isSet(quit);
  if (o.quit_when_done && !o.run && !p.isSet(replay)) {
    return fail(
        "--quit-when-done needs --run (there would be no run to wait for) or --replay with --screenshot");
  }
  if (o.quit_when_done && p.isSet(replay) && !p.isSet(screenshot))
    return fail("--quit-when-done with --replay needs --screenshot");
  if (o.quit_when_done && o.run && o.mode != RunMode::Auto)
    return fail("--quit-when-done needs --mode auto (nobody would press Next)");
  if (p.isSet(db) && p.isSet(no_db)) return fail("--db and --no-db contradict each other");
  if (p.isSet(db)) o.db = p.value(db);
  o.no_db = p.isSet(no_db);
  if (p.isSet(screenshot)) o.screenshot = p.value(screenshot);
  if (p.isSet(replay)) {
    bool ok = false;
    const qlonglong id = p.value(replay).toLongLong(&ok);
    if (!ok || id < 1)
      return fail("--replay: '" + p.value(replay) + "' is not a run id (a whole number from 1)");
    if (o.run)
      return fail("--replay and --run contradict each other: a replay sends nothing to the cell");
    if (o.no_db) return fail("--replay needs the run log; it contradicts --no-db");
    o.replay = id;
  }
  if (p.isSet(replay_step)) {
    bool ok = false;
    const int step = p.value(replay_step).toInt(&ok);
    if (!p.isSet(replay)) return fail("--replay-step needs --replay");
    if (!ok || step < 1)
      return fail("--replay-step: '" + p.value(replay_step) + "' is not an action number (from 1)");
    o.replay_step = step;
  }
  if (p.isSet(robot)) {
    const QStringList parts = p.value(robot).split('.');
    bool valid = parts.size() == 4;
    for (const QString& part : parts) {
      bool ok = false;
      const int v = part.toInt(&ok);
      valid = valid && ok && v >= 0 && v <= 255;
    }
    if (!valid)
      return fail("--robot: '" + p.value(robot) +
                  "' is not a dotted IPv4 address such as 192.168.1.10");
    o.robot = p.value(robot).toStdString();
    if (!p.isSet(speed)) o.speed = 0.3;  // a real arm starts slow, until the operator raises it
  }
  const auto port = [&](const QCommandLineOption& option, std::uint16_t& into) {
    if (!p.isSet(option)) return true;
    bool ok = false;
    const int v = p.value(option).toInt(&ok);
    if (!ok || v < 1 || v > 65535) {
      out.error = "--" + option.names().front() + ": '" + p.value(option) +
                  "' is not a port from 1 to 65535";
      return false;
    }
    if (!o.robot) {
      out.error = "--" + option.names().front() + " needs --robot";
      return false;
    }
    into = static_cast<std::uint16_t>(v);
    return true;
  };
  if (!port(rtde_port, o.rtde_port) || !port(secondary_port, o.secondary_port) ||
      !port(dashboard_port, o.dashboard_port) || !port(gripper_port, o.gripper_port)) {
    return out;
  }
  if (p.isSet(record)) o.record_dir = p.value(record);
  if (p.isSet(camera)) {
    const QString c = p.value(camera);
    if (c.startsWith("recording:") && c.size() > 10) {
      o.playback = c.mid(10);
    } else if (c == "realsense" || c.startsWith("realsense:")) {
      if (!o.robot)
        return fail("--camera realsense: the live camera looks at a real cell; it needs --robot");
      o.realsense = c.startsWith("realsense:") ? c.mid(10).toStdString() : std::string();
    } else if (c != "twin") {
      return fail("--camera: '" + c + "' is not twin, recording:FOLDER or realsense[:SERIAL]");
    }
    if (o.playback && o.robot)
      return fail(
          "--camera recording: plays a recording on the simulated cell; it contradicts --robot");
  }
  if (p.isSet(gripper_serial)) {
    if (!o.robot) return fail("--gripper-serial needs --robot");
    if (p.isSet(gripper_port))
      return fail("--gripper-serial and --gripper-port choose the gripper's link both; give one");
    o.gripper_serial = p.value(gripper_serial).toStdString();
  }
  o.reset_layout = p.isSet(reset_layout);
  o.dark = p.isSet(dark);
  return out;
}

}  // namespace busboy
