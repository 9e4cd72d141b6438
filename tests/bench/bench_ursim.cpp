// The UR driver against busboy's emulator on loopback, in real time:
//  - command to motion: from sending a move's program to the first RTDE sample in which the arm
//    moved (the URScript parse, the program start, the controller's period and the stream);
//  - an e-Series controller's 500 Hz stream held for a while (60 s by default;
//  BUSBOY_STREAM_SECONDS to change): the
//    packages received against those sent, and the gaps between the controller's timestamps
//    (a dropped package shows as a gap of two periods or more).
// Run it while the console runs to see that the client keeps up: build/bin/bench_ursim
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <thread>
#include <vector>

#include "emulator/rtde_server.h"
#include "emulator/ursim.h"
#include "execution/cell_motion.h"
#include "rtde/rtde_client.h"
#include "ur/ur_arm.h"
#include "ur/ur_calibration.h"

namespace busboy {
namespace {

UrsimOptions freePorts() {
  UrsimOptions o;
  o.ports = UrPorts{0, 0, 0, 0, 0};
  o.controller.powered = true;
  return o;
}

void BM_CommandToMotionLatency(benchmark::State& state) {
  Ursim sim(freePorts());
  UrConnectionOptions c;
  c.ports = sim.ports();
  UrConnection connection(c);
  if (!connection.connect().ok()) {
    state.SkipWithError("cannot connect to the emulator");
    return;
  }
  const RobotModel model = calibratedModel(defaultCellRobot(), *connection.kinematics());
  UrArm arm(connection, model);
  JointVector q = CellMotion(defaultCellRobot(), defaultCell()).home();
  std::vector<double> latencies;
  double sign = 1.0;
  for (auto _ : state) {
    q[0] += 0.02 * sign;
    sign = -sign;
    const DeviceResult r = arm.moveJoints(q, 1.4, 1.05, {});
    if (!r) {
      state.SkipWithError(r.message.c_str());
      return;
    }
    latencies.push_back(arm.lastStartLatency());
    state.SetIterationTime(arm.lastStartLatency());
  }
  std::sort(latencies.begin(), latencies.end());
  state.counters["median_ms"] = 1000.0 * latencies[latencies.size() / 2];
  state.counters["worst_ms"] = 1000.0 * latencies.back();
}
BENCHMARK(BM_CommandToMotionLatency)
    ->UseManualTime()
    ->Iterations(50)
    ->Unit(benchmark::kMillisecond);

void BM_Rtde500HzStream(benchmark::State& state) {
  const char* env = std::getenv("BUSBOY_STREAM_SECONDS");
  const double seconds = env ? std::max(1.0, std::atof(env)) : 60.0;
  UrsimOptions e_series = freePorts();
  e_series.controller.arm = "ur5e";  // an e-Series controller streams at 500 Hz (a CB3 at 125)
  Ursim sim(e_series);
  for (auto _ : state) {
    RtdeClientOptions o;
    o.port = sim.ports().rtde;
    o.outputs = urArmOutputs();
    RtdeClient client(o);
    if (!client.connect().ok()) {
      state.SkipWithError("cannot connect to the emulator's RTDE");
      return;
    }
    // Every package's timestamp, read as they come (polling faster than the stream).
    std::vector<double> stamps;
    stamps.reserve(static_cast<std::size_t>(seconds * 520));
    double last = -1.0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::uint64_t seen = 0;
    while (std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      if (client.packagesReceived() == seen) continue;
      seen = client.packagesReceived();
      const auto latest = client.latest();
      const double t = latest->package.getDouble("timestamp");
      if (t != last) stamps.push_back(t);
      last = t;
    }
    const std::uint64_t received = client.packagesReceived();
    client.disconnect();
    std::vector<double> gaps;
    for (std::size_t i = 1; i < stamps.size(); ++i) gaps.push_back(stamps[i] - stamps[i - 1]);
    std::sort(gaps.begin(), gaps.end());
    state.counters["seconds"] = seconds;
    state.counters["received"] = static_cast<double>(received);
    state.counters["rate_hz"] = static_cast<double>(received) / seconds;
    state.counters["lost"] = client.lost() ? 1.0 : 0.0;
    state.counters["gap_p999_ms"] = gaps.empty() ? 0.0 : 1000.0 * gaps[gaps.size() * 999 / 1000];
    state.counters["gap_max_ms"] = gaps.empty() ? 0.0 : 1000.0 * gaps.back();
  }
  state.counters["sent"] = static_cast<double>(sim.rtde().packagesSent());
}
BENCHMARK(BM_Rtde500HzStream)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace busboy

BENCHMARK_MAIN();
