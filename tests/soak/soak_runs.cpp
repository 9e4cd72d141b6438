#include "soak_runs.h"

#include <algorithm>

#include "plan_panel.h"
#include "run_database.h"
#include "run_log.h"
#include "status_widgets.h"

namespace busboy::soak {

namespace {

constexpr Tier kTiers[] = {Tier::Cups0, Tier::One, Tier::Two};
constexpr auto kRunLimit = std::chrono::minutes(5);  // a Tier 2 run takes seconds at pace 0

// Runs one fault through: waits for the run to be under way, injects, waits for the banner and
// checks its words, then acknowledges and resumes. "" or what went wrong.
std::string faultOneRun(SoakConsole& c, Fault fault, int started_before, RunsFigures& figures) {
  // The snapshot is the last run's until this one has started.
  if (!waitFor([&] { return c.runsStarted() > started_before; }, kRunLimit))
    return "the run never started";
  const int ended_before = c.runsEnded();
  if (!waitFor([&] { return c.actionsDone() >= 1 || c.runsEnded() > ended_before; }, kRunLimit))
    return "the run never got going";
  if (c.runsEnded() > ended_before) return "the run ended before its fault could be injected";
  if (std::string why = c.inject(fault); !why.empty()) return "could not inject: " + why;
  ++figures.faults_injected;
  const bool held = waitFor(
      [&] {
        return c.state() == RunState::Faulted || c.state() == RunState::Paused ||
               c.runsEnded() > ended_before;
      },
      std::chrono::seconds(90));
  if (!held || c.runsEnded() > ended_before) {
    return std::string("the run went on through the ") + toString(fault) + " (state " +
           std::string(toString(c.state())) + ")";
  }
  if (!waitFor([&] { return c.window().banner()->isVisible(); }, std::chrono::seconds(30)))
    return "no banner";
  const std::string banner = c.window().banner()->text().toStdString();
  std::string lower = banner;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (lower.find(expectedWords(fault)) == std::string::npos) {
    return std::string("the banner of a ") + toString(fault) + " says '" + banner + "'";
  }
  ++figures.faults_reported;
  const std::string line = std::string(toString(fault)) + ": " + banner;
  const bool first_of_kind = std::none_of(
      figures.fault_messages.begin(), figures.fault_messages.end(),
      [&](const std::string& m) { return m.rfind(std::string(toString(fault)) + ":", 0) == 0; });
  if (first_of_kind) figures.fault_messages.push_back(line);
  if (!c.acknowledgeAndResume())
    return std::string("could not acknowledge and resume after a ") + toString(fault);
  return {};
}

}  // namespace

RunsFigures soakRuns(SoakConsole& c, const std::string& station, int runs, int fault_every,
                     int progress) {
  RunsFigures f;
  f.station = station;
  const auto start = std::chrono::steady_clock::now();
  int faults = 0;
  for (int i = 0; i < runs; ++i) {
    const std::string at = "run " + std::to_string(i + 1) + ": ";
    const Fault fault =
        fault_every > 0 && (i + 1) % fault_every == 0 ? kFaultCycle[faults++ % 5] : Fault::None;
    // A faulted run is on a Tier 2 table, whose run has actions (and looks) left after the first:
    // on a Tier 0 table the run may end before the faulted device is used again.
    c.window().generateTable(fault != Fault::None ? Tier::Two : kTiers[i % 3],
                             static_cast<std::uint64_t>(i + 1));
    c.window().planPanel()->setChoice(PolicyChoice{
        "consolidate", 0.0, 60.0, static_cast<std::uint64_t>(i + 1), RunMode::Auto, 1.0});
    const int started_before = c.runsStarted();
    const int ended_before = c.runsEnded();
    if (const Result<void> started = c.window().startRun(); !started) {
      f.problems.push_back(at + "refused to start: " + started.reason);
      continue;
    }
    if (fault != Fault::None) {
      if (std::string why = faultOneRun(c, fault, started_before, f); !why.empty())
        f.problems.push_back(at + why);
    }
    if (!waitFor([&] { return c.runsEnded() > ended_before; }, kRunLimit)) {
      f.problems.push_back(at + "did not end (state " + std::string(toString(c.state())) +
                           ", banner '" + c.window().banner()->text().toStdString() + "')");
      break;
    }
    c.engine().waitIdle();
    ++f.runs;
    const std::optional<RunMetrics> result = c.engine().lastResult();
    if (!result) {
      f.problems.push_back(at + "no result");
      continue;
    }
    if (result->cleared) ++f.cleared;
    f.items += result->items;
    f.binned += result->binned;
    f.actions_done += static_cast<int>(result->records.size());
    {
      const RunDatabase db(c.database());
      const int logged = static_cast<int>(readActions(db, c.engine().lastRunId()).size());
      f.actions_logged += logged;
      if (logged != static_cast<int>(result->records.size())) {
        f.problems.push_back(at + std::to_string(result->records.size()) + " actions done, " +
                             std::to_string(logged) + " logged");
      }
    }
    const long rss = residentKib();
    if (f.runs == 1) f.rss_kib_first = rss;
    if (f.runs <= 50) f.rss_kib_at_50 = rss;
    f.rss_kib_last = rss;
    if (f.runs % 50 == 0) f.rss_kib_every_50.push_back(rss);
    if (progress > 0 && f.runs % progress == 0) {
      std::printf("soak: %s: %d runs, %d cleared, %d/%d faults reported, RSS %ld KiB\n",
                  station.c_str(), f.runs, f.cleared, f.faults_reported, f.faults_injected, rss);
      std::fflush(stdout);
    }
  }
  f.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return f;
}

}  // namespace busboy::soak
