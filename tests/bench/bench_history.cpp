// The History dock on a database of 10,000 runs with 20 actions each (built once, in one
// transaction with prepared statements): opening the dock (the worker's read, the table model,
// the charts drawn: the panel rendered offscreen into an image, both chart tabs) and a filter
// change's redraw (the same rendering). Targets: open with its charts at most 1 s, a filter
// redraw at most 200 ms. Also the parts: the read alone, and the chart numbers alone.
//
//   QT_QPA_PLATFORM=offscreen build/bin/bench_history [--runs=N] [--write-db=FILE]
//
// --write-db=FILE only writes such a database (for looking at the dock) and exits.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <random>

#include <QApplication>
#include <QDateTime>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QVariant>

#include "history_panel.h"
#include "run_database.h"
#include "run_history.h"

namespace busboy {
namespace {

int g_runs = 10000;
constexpr int kActionsPerRun = 20;

// `runs` runs over 60 days of four policies on five tiers, live and batch, with their actions.
void writeHistory(const std::filesystem::path& path, int runs) {
  const RunDatabase db(path);
  std::mt19937 rng(12);
  const char* policies[] = {"random", "pull", "stack", "consolidate"};
  const double speed[] = {1.0, 0.85, 0.8, 0.7};  // time to clear relative to random
  const char* kinds[] = {"grasp", "multi-grasp", "pull", "stack", "pull-grasp", "stack-grasp"};
  std::normal_distribution<double> noise(0.0, 0.12);
  std::uniform_int_distribution<int> second(0, 86399);
  db.exec("BEGIN");
  QSqlQuery run = db.query();
  run.prepare(
      "INSERT INTO runs (started_at, ended_at, status, policy, parameters, mode, seed, scene, cell, simulated, source,"
      " tier, scene_index, table_label, time_s, elapsed_s, actions, trips, binned, dropped, left_on_table, failures,"
      " opt, cleared) VALUES (?, ?, ?, ?, '{\"bin_delay_s\":0.0}', 'auto', ?, '{}', 'simulated cell (twin)', 1, ?, ?,"
      " ?, ?, ?, ?, ?, ?, ?, 0, 0, 0, ?, 1)");
  QSqlQuery action = db.query();
  action.prepare(
      "INSERT INTO actions (run_id, row, action_index, action, kind, reason, predicted_s, measured_s, outcome,"
      " decided_by, started_s) VALUES (?, ?, ?, ?, ?, 'bench', ?, ?, ?, 'auto', ?)");
  const std::int64_t day0 = 19800;  // 2024-03-18
  for (int i = 0; i < runs; ++i) {
    const int p = i % 4;
    const int tier = (i / 4) % 5;
    const std::int64_t ms = (day0 + i * 60 / runs) * 86'400'000LL + second(rng) * 1000LL;
    const QString started = QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC).toString(Qt::ISODateWithMs);
    const double time_s = 200.0 * speed[p] * (1.0 + 0.2 * tier) * std::max(0.5, 1.0 + noise(rng));
    const double opt = std::max(1.0, (1.0 / speed[p]) * (1.0 + noise(rng)));
    int v = 0;
    run.bindValue(v++, started);
    run.bindValue(v++, started);
    run.bindValue(v++, i % 97 == 0 ? QString("aborted") : QString("done"));
    run.bindValue(v++, QString(policies[p]));
    run.bindValue(v++, QString::number(i));
    run.bindValue(v++, i % 3 == 0 ? QString("live") : QString("batch"));
    run.bindValue(v++, tier);
    run.bindValue(v++, i / 20);
    run.bindValue(v++, QString("Tier %1, scene %2").arg(tier).arg(i / 20));
    run.bindValue(v++, time_s);
    run.bindValue(v++, time_s * 1.1);
    run.bindValue(v++, kActionsPerRun);
    run.bindValue(v++, 12);
    run.bindValue(v++, static_cast<int>(12 * opt));
    run.bindValue(v++, opt);
    db.exec(run, "bench run");
    const qlonglong id = run.lastInsertId().toLongLong();
    for (int a = 0; a < kActionsPerRun; ++a) {
      const char* kind = kinds[(i + a * 7) % 6];
      int k = 0;
      action.bindValue(k++, id);
      action.bindValue(k++, a);
      action.bindValue(k++, a);
      action.bindValue(k++, QString("%1 cup-%2").arg(kind).arg(a));
      action.bindValue(k++, QString(kind));
      action.bindValue(k++, time_s / kActionsPerRun);
      action.bindValue(k++, time_s / kActionsPerRun);
      action.bindValue(k++, QString("succeeded"));
      action.bindValue(k++, time_s * a / kActionsPerRun);
      db.exec(action, "bench action");
    }
  }
  db.exec("COMMIT");
}

// The benchmark database, written once.
const std::filesystem::path& database() {
  static QTemporaryDir dir;
  static const std::filesystem::path path = [] {
    const std::filesystem::path p = dir.filePath("runs.sqlite").toStdString();
    QElapsedTimer clock;
    clock.start();
    writeHistory(p, g_runs);
    std::fprintf(stderr, "bench_history: %d runs x %d actions written in %lld ms\n", g_runs,
                 kActionsPerRun, static_cast<long long>(clock.elapsed()));
    return p;
  }();
  return path;
}

// Draws the panel as it is on screen, with each chart tab in turn in front.
void render(HistoryPanel& panel) {
  for (int tab = 0; tab < panel.charts()->tabs()->count(); ++tab) {
    panel.charts()->tabs()->setCurrentIndex(tab);
    const QImage image = panel.grab().toImage();
    benchmark::DoNotOptimize(image.constBits());
  }
}

void waitLoaded(HistoryPanel& panel) {
  if (!panel.loading()) return;
  QEventLoop loop;
  QObject::connect(&panel, &HistoryPanel::reloaded, &loop, &QEventLoop::quit);
  loop.exec();
}

void BM_ReadRuns(benchmark::State& state) {
  const std::filesystem::path& path = database();
  for (auto _ : state) {
    const RunHistory history(path);
    benchmark::DoNotOptimize(history.readRuns());
  }
  state.counters["runs"] = g_runs;
}
BENCHMARK(BM_ReadRuns)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ChartData(benchmark::State& state) {
  const std::vector<RunSummary> runs = RunHistory(database()).readRuns();
  for (auto _ : state)
    benchmark::DoNotOptimize(chartData(runs, applyFilter(runs, HistoryFilter{})));
}
BENCHMARK(BM_ChartData)->Unit(benchmark::kMillisecond)->UseRealTime();

// Open: a new panel reads the database on its worker, fills its table and draws its charts.
void BM_OpenDock(benchmark::State& state) {
  const std::filesystem::path& path = database();
  std::unique_ptr<HistoryPanel> panel;
  for (auto _ : state) {
    state.PauseTiming();  // the last panel's teardown is not the opening
    panel.reset();
    state.ResumeTiming();
    panel = std::make_unique<HistoryPanel>();
    panel->resize(1600, 520);
    panel->show();
    panel->setDatabase(path);
    waitLoaded(*panel);
    render(*panel);
    if (panel->browser().rowCount() != static_cast<std::size_t>(g_runs))
      state.SkipWithError("not every run was read");
  }
}
BENCHMARK(BM_OpenDock)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// A filter change: the table, the chart numbers and the charts again, rendered.
void BM_FilterRedraw(benchmark::State& state) {
  HistoryPanel panel;
  panel.resize(1600, 520);
  panel.show();
  panel.setDatabase(database());
  waitLoaded(panel);
  render(panel);
  HistoryFilterBar* bar = panel.filterBar();
  int step = 0;
  std::size_t shown = 0;
  double worst_ms = 0.0;
  for (auto _ : state) {
    QElapsedTimer clock;
    clock.start();
    switch (step++ % 4) {
      case 0:
        bar->policyBox()->setCurrentIndex(bar->policyBox()->findData(QString("consolidate")));
        break;
      case 1: bar->tierBox()->setCurrentIndex(bar->tierBox()->findData(4)); break;
      case 2:
        bar->sourceBox()->setCurrentIndex(bar->sourceBox()->findData(QString("batch")));
        break;
      default: bar->clear(); break;  // every run again: the largest redraw
    }
    render(panel);
    worst_ms = std::max(worst_ms, static_cast<double>(clock.nsecsElapsed()) / 1e6);
    shown += panel.browser().rowCount();
  }
  state.counters["worst_ms"] = worst_ms;
  state.counters["shown_runs"] =
      benchmark::Counter(static_cast<double>(shown), benchmark::Counter::kAvgIterations);
  state.counters["dots_drawn"] = panel.charts()->dotsDrawn(HistoryChartViews::Chart::DaysTime);
}
BENCHMARK(BM_FilterRedraw)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(40);

}  // namespace
}  // namespace busboy

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--runs=", 7) == 0) busboy::g_runs = std::atoi(argv[i] + 7);
    if (std::strncmp(argv[i], "--write-db=", 11) == 0) {
      busboy::writeHistory(argv[i] + 11, busboy::g_runs);
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
