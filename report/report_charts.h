// The report's charts, painted into images with QPainter (no widgets, so reports are made
// without a window): time or OpT per policy and tier as bars with their spread, time or OpT over
// the days per policy, and one run's timeline of actions coloured by outcome.
#pragma once

#include <vector>

#include <QImage>

#include "history_charts.h"
#include "run_history.h"

namespace busboy {

// `width` x `height` pixels, white.
QImage drawPerPolicy(const PerPolicyChart& chart, ChartMetric metric, int width = 900,
                     int height = 360);
QImage drawOverDays(const std::vector<PolicyDays>& days, ChartMetric metric, int width = 900,
                    int height = 360);
QImage drawTimeline(const std::vector<TimelineAction>& timeline, int width = 900, int height = 90);

}  // namespace busboy
