// The colours of an action's outcome, one set for the console's timelines (the Run dock, the
// History's compare) and the reports: green succeeded, amber failed or closed empty, grey
// skipped by the operator, red stopped (cancelled, faulted, ...).
#pragma once

#include <string>

#include <QColor>

namespace busboy {

inline QColor outcomeColour(const std::string& outcome) {
  if (outcome == "succeeded") return QColor(70, 170, 90);
  if (outcome == "skipped") return QColor(150, 150, 150);
  if (outcome == "empty grasp" || outcome == "failed") return QColor(220, 150, 40);
  return QColor(210, 60, 60);
}

}  // namespace busboy
