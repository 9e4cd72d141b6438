// A past run replayed decision by decision, worked out without Qt: for each logged action (skips
// included) the frame it was decided on, what the detector saw then, the table as perceived, the
// arm's joints when it began and the action itself, and what the Plan and Run docks say of it.
// Nothing here reaches a device: a replay reads the run database and the frames beside it only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/joints.h"
#include "perception/item_detector.h"
#include "planning/action.h"
#include "run_log.h"
#include "run_presenter.h"

namespace busboy {

// A run as the log holds it, read once. (The NOLINT: as for LoggedRun, run_log.h.)
struct ReplayRecord {  // NOLINT(bugprone-exception-escape)
  std::filesystem::path database;
  LoggedRun run;
  std::vector<LoggedAction> actions;
  std::vector<LoggedFrame> frames;
  std::vector<LoggedEvent> events;
};

// Reads run `run`; throws RunLogError when there is no such run, or it has no actions to replay.
ReplayRecord loadReplay(const RunDatabase& db, std::int64_t run);

// One decision, for the views.
struct ReplayStep {
  int number = 0;                              // 1-based, of ReplayRecord::actions
  const LoggedAction* logged = nullptr;        // into the record
  std::optional<Action> action;                // nullopt for a version-1 row (no geometry kept)
  std::optional<TableState> perceived;         // the table the decision was made on
  std::shared_ptr<const Detection> detection;  // what the detector saw in its frame
  std::filesystem::path frame_folder;          // the images; empty when none were kept
  std::optional<JointVector> arm_q;            // rad
  std::vector<std::string> problems;           // what of this step could not be read, and why
};

// `step` in [0, actions.size()); InternalError otherwise.
ReplayStep replayStep(const ReplayRecord& record, int step);

// The Plan and Run docks' view of step `step`: the decision, its reason, what came of it, the
// run's figures and timeline; every run button off; the banner says it is a replay.
RunPresentation presentReplay(const ReplayRecord& record, int step);

// The recorded detection against the current detector's on the same frame, in a few lines: the
// counts, items added or lost, kinds and stacks that changed, the largest centre shift.
std::vector<std::string> compareDetections(const Detection& recorded, const Detection& current);

}  // namespace busboy
