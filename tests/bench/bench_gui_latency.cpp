// How responsive the console's GUI thread stays while a run goes on: a 10 ms timer on the GUI
// thread of the whole main window (offscreen), and how late each of its ticks fires while an
// Auto run with perception clears a Tier 2 table on the simulated cell. Reported as counters:
// the lateness's median, 99th percentile and worst, in ms (target: p99 at most 50 ms), and the
// twin view's frame rate during the run.
//
//   QT_QPA_PLATFORM=offscreen build/bin/bench_gui_latency [--benchmark_repetitions=N]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTimer>

#include "main_window.h"
#include "run_engine.h"
#include "simulated_station.h"

namespace busboy {
namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

// One Auto run per iteration (Tier 2, seeds 3, 4, ...); `pace` 0 runs the arm as fast as the
// machine goes (the engine thread never rests), 0.25 four times real time, 1 real time.
void BM_GuiTimerLatencyDuringAutoRun(benchmark::State& state) {
  const double pace = static_cast<double>(state.range(0)) / 100.0;
  QTemporaryDir dir;
  SimulatedStationOptions station;
  station.pace = pace;
  RunEngine engine(EngineOptions{[station] { return std::make_unique<SimulatedStation>(station); },
                                 dir.filePath("runs.sqlite").toStdString()});
  MainWindow window(engine, WindowOptions{dir.filePath("busboy.ini"), true, {}});
  window.show();
  std::vector<double> late_ms;
  std::vector<double> fps;
  int seed = 3;
  for (auto _ : state) {
    window.generateTable(Tier::Two, static_cast<std::uint64_t>(seed++));
    engine.waitIdle();
    QCoreApplication::processEvents();
    window.planPanel()->setChoice(PolicyChoice{"consolidate", 0.0, 60.0, 3, RunMode::Auto, 1.0});
    QEventLoop loop;
    QObject::connect(&engine, &RunEngine::runEnded, &loop, &QEventLoop::quit);
    QTimer tick;
    tick.setTimerType(Qt::PreciseTimer);
    QElapsedTimer clock;
    qint64 last = 0;
    QObject::connect(&tick, &QTimer::timeout, [&] {
      const qint64 now = clock.nsecsElapsed();
      if (last > 0) late_ms.push_back(std::max(0.0, static_cast<double>(now - last) / 1e6 - 10.0));
      last = now;
    });
    const std::uint64_t frames0 = window.twinView()->framesDrawn();
    QElapsedTimer run_clock;
    if (!window.startRun()) {
      state.SkipWithError("the run did not start");
      return;
    }
    clock.start();
    run_clock.start();
    tick.start(10);
    loop.exec();
    tick.stop();
    fps.push_back(1000.0 * static_cast<double>(window.twinView()->framesDrawn() - frames0) /
                  static_cast<double>(run_clock.elapsed()));
  }
  state.counters["late_p50_ms"] = percentile(late_ms, 0.50);
  state.counters["late_p99_ms"] = percentile(late_ms, 0.99);
  state.counters["late_max_ms"] = percentile(late_ms, 1.0);
  state.counters["ticks"] = static_cast<double>(late_ms.size());
  state.counters["twin_fps"] = fps.empty() ? 0.0 : percentile(fps, 0.5);
}
// The argument is the pace in percent: 100 is the arm in real time, as an operator sees it.
BENCHMARK(BM_GuiTimerLatencyDuringAutoRun)
    ->Arg(0)
    ->Iterations(20)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_GuiTimerLatencyDuringAutoRun)
    ->Arg(25)
    ->Iterations(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_GuiTimerLatencyDuringAutoRun)
    ->Arg(100)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace busboy

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
