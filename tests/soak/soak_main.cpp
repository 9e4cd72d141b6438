// console_soak: the console's long-run and power-loss soak (issue 15). Offscreen, on loopback.
//   console_soak [--sim-runs N] [--ursim-runs N] [--fault-every K] [--kills N] [--seed S]
//                [--console PATH] [--progress N]
// Prints the figures; exits 1 when any run lost an action, crashed, ran through a fault without
// reporting it, or memory grew by more than 5% from run 50 to the last (with 100 runs or more).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <QApplication>
#include <QTemporaryDir>

#include "cli/command_line.h"
#include "long_run_memory.h"
#include "robot_station.h"
#include "simulated_station.h"
#include "soak_runs.h"

namespace busboy::soak {
namespace {

struct SoakOptions {
  int sim_runs = 500;
  int ursim_runs = 100;
  int fault_every = 10;
  int kills = 50;
  int progress = 50;
  std::uint64_t seed = 1;
  std::optional<std::string> console;
  bool help = false;
  bool version = false;
};

bool report(const RunsFigures& f) {
  const double growth = f.rss_kib_at_50 > 0
                            ? 100.0 * static_cast<double>(f.rss_kib_last - f.rss_kib_at_50) /
                                  static_cast<double>(f.rss_kib_at_50)
                            : 0.0;
  std::printf(
      "%s: %d runs in %.0f s, %d cleared, %d of %d items binned; faults %d injected, %d reported on the banner; actions %d done, %d logged; "
      "RSS %ld KiB after run 1, %ld after run 50, %ld after run %d (%+.2f%%)\n",
      f.station.c_str(), f.runs, f.wall_s, f.cleared, f.binned, f.items, f.faults_injected,
      f.faults_reported, f.actions_done, f.actions_logged, f.rss_kib_first, f.rss_kib_at_50,
      f.rss_kib_last, f.runs, growth);
  if (!f.rss_kib_every_50.empty()) {
    std::printf("  RSS (KiB) after every 50 runs:");
    for (const long kib : f.rss_kib_every_50) std::printf(" %ld", kib);
    std::printf("\n");
  }
  for (const std::string& m : f.fault_messages) std::printf("  banner, %s\n", m.c_str());
  for (const std::string& p : f.problems) std::printf("  PROBLEM: %s\n", p.c_str());
  bool ok = f.problems.empty() && f.faults_reported == f.faults_injected &&
            f.actions_done == f.actions_logged;
  if (f.runs >= 100 && growth > 5.0) {
    std::printf("  PROBLEM: resident memory grew %.2f%% from run 50 to run %d (at most 5%%)\n",
                growth, f.runs);
    ok = false;
  }
  return ok;
}

}  // namespace
}  // namespace busboy::soak

int main(int argc, char** argv) {
  using namespace busboy;
  using namespace busboy::soak;
  keepLargeBuffersMapped();  // as busboy's main does: the soak measures the console as it runs
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  SoakOptions o;
  cli::CommandLine line(o.help, o.version);
  line.option("--sim-runs", o.sim_runs, cli::count(0));
  line.option("--ursim-runs", o.ursim_runs, cli::count(0));
  line.option("--fault-every", o.fault_every, cli::count(0));
  line.option("--kills", o.kills, cli::count(0));
  line.option("--progress", o.progress, cli::count(0));
  line.option("--seed", o.seed, cli::seed());
  line.option("--console", o.console);
  const std::string error = line.parse(std::vector<std::string>(argv + 1, argv + argc));
  if (!error.empty()) {
    std::cerr << "console_soak: " << error << "\n";
    return 2;
  }
  if (o.help || o.version) {
    std::cout
        << "console_soak [--sim-runs N] [--ursim-runs N] [--fault-every K] [--kills N] [--seed S] [--console PATH] [--progress N]\n";
    return 0;
  }
  bool ok = true;
  QTemporaryDir dir;
  const std::filesystem::path root = dir.path().toStdString();
  if (o.sim_runs > 0) {
    std::filesystem::create_directories(root / "sim");
    SimulatedStationOptions station;
    station.pace = 0.0;
    SoakConsole console([station] { return std::make_unique<SimulatedStation>(station); },
                        root / "sim", nullptr);
    ok = report(soakRuns(console, "simulated cell", o.sim_runs, o.fault_every, o.progress)) && ok;
  }
  if (o.ursim_runs > 0) {
    std::filesystem::create_directories(root / "ursim");
    UrsimOptions emulator;
    emulator.ports = UrPorts{0, 0, 0, 0, 0};  // free loopback ports
    emulator.controller.time_scale = 10.0;    // the arm ten times faster than a real one
    Ursim sim(emulator);
    RobotStationOptions station;
    station.connection.ports = sim.ports();
    SoakConsole console([station] { return std::make_unique<RobotStation>(station); },
                        root / "ursim", &sim);
    ok = report(soakRuns(console, "busboy-ursim", o.ursim_runs, o.fault_every, o.progress)) && ok;
  }
  if (o.kills > 0) {
    if (!o.console) {
      std::cerr << "console_soak: --kills needs --console, the busboy executable\n";
      return 2;
    }
    std::filesystem::create_directories(root / "kills");
    const KillFigures f =
        soakKills(*o.console, root / "kills", o.kills, static_cast<unsigned>(o.seed));
    std::printf(
        "kill -9: %d runs in %.0f s, %d killed (%d mid-run, marked interrupted); %d databases opened with integrity ok; "
        "%d ended actions seen before the kills, %d kept\n",
        f.runs, f.wall_s, f.killed, f.interrupted, f.databases_opened, f.actions_seen,
        f.actions_kept);
    for (const std::string& p : f.problems) std::printf("  PROBLEM: %s\n", p.c_str());
    ok = ok && f.problems.empty() && f.actions_seen == f.actions_kept;
  }
  std::printf("%s\n", ok ? "soak: PASS" : "soak: FAIL");
  return ok ? 0 : 1;
}
