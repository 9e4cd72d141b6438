// busboy's command line (QCommandLineParser): what the console starts with, every bad value
// refused with a message naming the option and what it takes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <QString>
#include <QStringList>

#include "run/run_state.h"
#include "scenario/tiers.h"

namespace busboy {

struct ConsoleOptions {
  bool offscreen = false;
  std::string policy = "consolidate";
  Tier tier = Tier::Two;
  std::uint64_t seed = 1;
  std::optional<QString> scene_file;
  std::optional<QString>
      cell_file;  // --cell: the cell file (read by main); nullopt the design's cell
  RunMode mode = RunMode::Step;
  double speed = 1.0;  // the arm's speed fraction, (0, 1]
  double pace = 1.0;   // wall seconds per simulated second of motion; 0 as fast as possible
  double bin_delay_s = 0.0;
  double drop_penalty_s = 60.0;
  bool noise = true;
  bool run = false;
  bool quit_when_done = false;
  std::optional<QString> db;  // nullopt: the default place
  bool no_db = false;
  std::optional<QString> screenshot;
  std::optional<std::int64_t> replay;  // the run to replay
  int replay_step = 1;                 // 1-based
  // The cell's robot: a UR controller (or busboy-ursim) at this IPv4 address; nullopt: the
  // simulated cell. Its ports, when not the controller's standard ones.
  std::optional<std::string> robot;
  std::uint16_t rtde_port = 30004;
  std::uint16_t secondary_port = 30002;
  std::uint16_t dashboard_port = 29999;
  std::uint16_t gripper_port = 63352;
  std::optional<std::string> gripper_serial;  // the gripper over Modbus RTU on this device
  std::optional<QString> record_dir;          // every run's frames recorded into a folder here
  std::optional<QString> playback;            // --camera recording:DIR
  std::optional<std::string>
      realsense;  // --camera realsense[:SERIAL] with --robot; "" for the first found
  bool reset_layout = false;
  bool dark = false;
};

struct ConsoleParse {
  ConsoleOptions options;
  std::optional<QString> error;  // what is wrong, for "busboy: <error>"
  bool help = false;
  bool version = false;
  QString help_text;
};

// `arguments` as QCoreApplication::arguments() gives them (the program first).
ConsoleParse parseConsoleOptions(const QStringList& arguments);

}  // namespace busboy
