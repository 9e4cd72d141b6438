#include "run_replay.h"

#include <algorithm>

#include "common/check.h"
#include "common/format.h"
#include "frame_store.h"
#include "perception/detection_file.h"
#include "perception/detection_score.h"
#include "planning/action_json.h"

namespace busboy {

ReplayRecord loadReplay(const RunDatabase& db, std::int64_t run) {
  ReplayRecord r;
  r.database = db.path();
  std::optional<LoggedRun> logged = readRun(db, run);
  if (!logged) throw RunLogError(db.path().string() + ": there is no run " + std::to_string(run));
  r.run = std::move(*logged);
  r.actions = readActions(db, run);
  if (r.actions.empty())
    throw RunLogError(db.path().string() + ": run " + std::to_string(run) +
                      " has no actions to replay");
  r.frames = readFrames(db, run);
  r.events = readEvents(db, run);
  return r;
}

ReplayStep replayStep(const ReplayRecord& record, int step) {
  BUSBOY_CHECK(
      step >= 0 && step < static_cast<int>(record.actions.size()),
      "replay step " + std::to_string(step) + " of " + std::to_string(record.actions.size()));
  ReplayStep out;
  out.number = step + 1;
  out.logged = &record.actions[static_cast<std::size_t>(step)];
  const LoggedAction& a = *out.logged;
  const std::string where =
      "run " + std::to_string(record.run.id) + ", action " + std::to_string(out.number);
  out.arm_q = a.arm_q;
  if (!a.action_json.is_null()) {
    try {
      out.action = actionFromJson(a.action_json, where);
    } catch (const std::exception& e) {
      out.problems.push_back(e.what());
    }
  } else {
    out.problems.push_back(where + ": logged by an older busboy, without the action's geometry");
  }
  if (!a.frame) {
    out.problems.push_back(where + ": no frame was kept for this decision");
    return out;
  }
  const auto frame = std::find_if(record.frames.begin(), record.frames.end(),
                                  [&](const LoggedFrame& f) { return f.seq == *a.frame; });
  if (frame == record.frames.end()) {
    out.problems.push_back(where + ": frame " + std::to_string(*a.frame) + " is not in the log");
    return out;
  }
  try {
    out.detection = std::make_shared<const Detection>(
        detectionFromText(frame->detections, where + ", detections"));
    out.perceived = detectionFromText(frame->perceived, where + ", perceived table").state;
  } catch (const std::exception& e) {
    out.problems.push_back(e.what());
  }
  if (!frame->folder.empty()) {
    const std::filesystem::path folder = FrameStore::locate(record.database, frame->folder);
    if (std::filesystem::exists(folder / "depth.png")) {
      out.frame_folder = folder;
    } else {
      out.problems.push_back(where + ": the frame's images are missing from " + folder.string());
    }
  }
  return out;
}

RunPresentation presentReplay(const ReplayRecord& record, int step) {
  const ReplayStep s = replayStep(record, step);
  const LoggedAction& a = *s.logged;
  const LoggedRun& run = record.run;
  RunPresentation p;  // every button off: nothing can be sent while replaying
  p.state_line = "Replay of run " + std::to_string(run.id) + ": action " +
                 std::to_string(s.number) + " of " + std::to_string(record.actions.size());
  p.banner = "Replaying run " + std::to_string(run.id) + " (" + run.policy + ", " +
             (run.table_label.empty() ? std::string("table of seed ") + std::to_string(run.seed)
                                      : run.table_label) +
             ", " + run.started_at.substr(0, 16) + " UTC): nothing is sent to any device.";
  p.offered_title = "Replayed decision " + std::to_string(s.number);
  p.offered = a.action;
  p.reason = a.reason;
  std::string outcome = a.decided_by == "skipped" ? std::string("skipped by the operator")
                                                  : a.outcome + " (" + a.decided_by + ")";
  if (a.predicted_s) outcome = "predicted " + formatFixed(*a.predicted_s, 1) + " s, " + outcome;
  if (a.decided_by != "skipped") outcome += ", took " + formatSeconds(a.measured_s);
  for (const std::string& e : a.effects) outcome += "; " + e;
  p.predicted = outcome;
  p.metrics_line = "run " + run.status + ": time " + formatFixed(run.time_s, 1) + " s, " +
                   std::to_string(run.actions) + " actions, " + std::to_string(run.trips) +
                   " trips, " + std::to_string(run.binned) + " binned, OpT " +
                   formatFixed(run.opt, 2) + ", " + std::to_string(run.failures) + " failures";
  p.figures.elapsed_s = run.elapsed_s;
  p.figures.time_s = run.time_s;
  p.figures.actions = run.actions;
  p.figures.trips = run.trips;
  p.figures.binned = run.binned;
  p.figures.opt = run.opt;
  p.figures.dropped = run.dropped;
  p.figures.failures = run.failures;
  p.figures.left = run.left_on_table;
  for (std::size_t i = 0; i < record.actions.size(); ++i) {
    const LoggedAction& r = record.actions[i];
    p.timeline.push_back(TimelineRow{static_cast<int>(i) + 1, r.kind, r.decided_by, r.predicted_s,
                                     r.measured_s, r.outcome});
  }
  return p;
}

std::vector<std::string> compareDetections(const Detection& recorded, const Detection& current) {
  const DetectionScore score = scoreDetection(recorded.state, current.state);
  std::vector<std::string> out;
  out.push_back("current detector: " + std::to_string(score.detected_items) +
                " items, recorded: " + std::to_string(score.true_items) + "; " +
                std::to_string(score.matched) + " found again, " +
                std::to_string(score.matched - score.kind_right) + " of another kind");
  double largest = 0.0;
  for (double e : score.centre_errors) largest = std::max(largest, e);
  if (!score.centre_errors.empty())
    out.push_back("largest centre shift " + formatFixed(largest * 1000.0, 1) + " mm");
  if (score.true_stacks > 0) {
    out.push_back(std::to_string(score.stacks_right) + " of " + std::to_string(score.true_stacks) +
                  " stacks the same");
  }
  if (score.mistakes.empty()) {
    out.push_back("no differences");
  } else {
    // Mistakes are worded against a truth: here the truth is what was recorded.
    for (const std::string& m : score.mistakes) out.push_back("differs: " + m);
  }
  return out;
}

}  // namespace busboy
