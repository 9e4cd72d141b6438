#include "run_report.h"

#include <fstream>

#include <QBuffer>
#include <QDateTime>
#include <QPdfWriter>
#include <QTextDocument>
#include <QUrl>

#include "common/format.h"
#include "frame_store.h"
#include "history_charts.h"
#include "history_filter.h"
#include "perception/rgbd_frame.h"
#include "report_charts.h"
#include "report_tables.h"
#include "run_history.h"
#include "run_log.h"

namespace busboy {
namespace {

std::string cell(const std::string& text, bool header = false) {
  return std::string(header ? "<th>" : "<td>") + escapeHtml(text) + (header ? "</th>" : "</td>");
}

std::string row(const std::vector<std::string>& cells, bool header = false) {
  std::string out = "<tr>";
  for (const std::string& c : cells) out += cell(c, header);
  return out + "</tr>\n";
}

const char* const kTable = "<table border=\"1\" cellspacing=\"0\" cellpadding=\"4\">\n";

std::string head(const std::string& title) {
  return "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + escapeHtml(title) +
         "</title>\n<style>body { font-family: sans-serif; } table { border-collapse: collapse; margin-bottom: 12px; }"
         " th { background: #eeeeee; } td, th { padding: 3px 6px; }</style></head><body>\n<h1>" +
         escapeHtml(title) + "</h1>\n";
}

std::string generated(const std::filesystem::path& database) {
  return "<p>Made by busboy on " +
         QDateTime::currentDateTimeUtc().toString("yyyy-MM-dd hh:mm").toStdString() + " UTC from " +
         escapeHtml(database.string()) + ".</p>\n";
}

std::string optionalFixed(const std::optional<double>& v, int decimals) {
  return v ? formatFixed(*v, decimals) : "-";
}

std::string tableOneHtml(const std::vector<TableOneRow>& rows) {
  std::string html = "<h2>Metrics (the paper's Table I)</h2>\n";
  html += kTable;
  html += row({"Tier", "Policy", "Runs", "Time (s)", "Objects per Trip", "Failures", "Time Ratio",
               "OpT Ratio"},
              true);
  std::string group;
  for (const TableOneRow& r : rows) {
    const bool random = r.policy == "random";
    html += row({r.group == group ? "" : r.group, r.policy, std::to_string(r.runs),
                 meanWithSpread(r.time_s, 1), meanWithSpread(r.opt, 2),
                 std::to_string(r.failures_total), random ? "-" : optionalFixed(r.time_ratio, 2),
                 random ? "-" : optionalFixed(r.opt_ratio, 2)});
    group = r.group;
  }
  html +=
      "</table>\n<p>Time and OpT: mean ± standard deviation over the runs; Failures: items left or dropped, in "
      "all runs; the ratios are against Random on the same tier (Time Ratio: Random's time over the policy's).</p>\n";
  return html;
}

std::string image(const std::string& name, int width) {
  return "<p><img src=\"" + name + "\" width=\"" + std::to_string(width) + "\"></p>\n";
}

std::string runsHtml(const std::vector<RunSummary>& runs, const std::vector<std::size_t>& shown) {
  std::string html = "<h2>Runs (" + std::to_string(shown.size()) + ")</h2>\n";
  html += kTable;
  html += row({"Run", "Started (UTC)", "Source", "Policy", "Table", "Status", "Time (s)", "OpT",
               "Failures"},
              true);
  for (const std::size_t i : shown) {
    const RunSummary& r = runs.at(i);
    html += row({"run " + std::to_string(r.id), r.started_at.substr(0, 19), r.source, r.policy,
                 r.table_label.empty() ? tierGroup(r.tier) : r.table_label, r.status,
                 optionalFixed(r.time_s, 1), optionalFixed(r.opt, 2), std::to_string(r.failures)});
  }
  return html + "</table>\n";
}

// The colour image of a frame, at most `width` px wide; null when it cannot be read.
QImage frameImage(const std::filesystem::path& folder, int width) {
  try {
    const RgbdFrame f = readFrame(folder);
    const QImage rgb(f.color.data(), f.intrinsics.width, f.intrinsics.height,
                     3 * f.intrinsics.width, QImage::Format_RGB888);
    return rgb.scaledToWidth(width, Qt::SmoothTransformation);  // a deep copy: the frame goes away
  } catch (const std::exception&) {
    return {};
  }
}

bool failed(const LoggedAction& a) {
  if (a.decided_by == "skipped") return false;
  if (a.outcome != "succeeded") return true;
  for (const std::string& e : a.effects) {
    if (e.find(" binned") == std::string::npos) return true;  // dropped, or an event
  }
  return false;
}

}  // namespace

std::string escapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

Report selectionReport(const std::vector<RunSummary>& runs, const std::vector<std::size_t>& shown,
                       const std::string& selection, const std::filesystem::path& database) {
  Report r;
  r.title = "busboy run history: " + std::to_string(shown.size()) + " runs";
  r.html = head(r.title) + generated(database) +
           "<p>Selection: " + escapeHtml(selection.empty() ? "every run" : selection) + ".</p>\n";
  r.html += tableOneHtml(tableOne(runs, shown));
  const HistoryCharts charts = chartData(runs, shown);
  r.images = {{"time-per-policy.png", drawPerPolicy(charts.per_policy, ChartMetric::Time)},
              {"opt-per-policy.png", drawPerPolicy(charts.per_policy, ChartMetric::OpT)},
              {"time-over-days.png", drawOverDays(charts.over_days, ChartMetric::Time)},
              {"opt-over-days.png", drawOverDays(charts.over_days, ChartMetric::OpT)}};
  r.html += "<h2>Charts</h2>\n";
  for (const ReportImage& i : r.images) r.html += image(i.name, 640);
  r.html += runsHtml(runs, shown);
  r.html += "</body></html>\n";
  return r;
}

Report runReport(const std::filesystem::path& database, std::int64_t id) {
  const RunHistory history(database);
  const RunDetails details = history.readDetails({id}).at(0);
  const RunSummary& s = details.summary;
  const RunDatabase db(database);
  const std::vector<LoggedAction> actions = readActions(db, id);
  const std::vector<LoggedFrame> frames = readFrames(db, id);
  const std::vector<LoggedEvent> events = readEvents(db, id);

  Report r;
  r.title = "busboy run " + std::to_string(id) + ": " + s.policy + " on " +
            (s.table_label.empty() ? tierGroup(s.tier) : s.table_label);
  r.html = head(r.title) + generated(database);
  r.html += std::string(kTable) + row({"Started (UTC)", s.started_at}) +
            row({"Status", s.status + (s.fault.empty() ? "" : ": " + s.fault)}) +
            row({"Source",
                 s.source + (s.simulated ? ", simulated cell" : ", robot") + " (" + s.cell + ")"}) +
            row({"Mode", s.mode}) + row({"Seed", std::to_string(s.seed)}) +
            row({"Elapsed", formatSeconds(s.elapsed_s)}) + "</table>\n";
  std::vector<RunSummary> one{s};
  r.html += tableOneHtml(tableOne(one, {0}));
  r.images.push_back({"timeline.png", drawTimeline(details.timeline)});
  r.html += "<h2>Timeline</h2>\n" + image("timeline.png", 640) + kTable;
  r.html +=
      row({"#", "Kind", "Decided", "Start (s)", "Took (s)", "Outcome", "What came of it", "Reason"},
          true);
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const LoggedAction& a = actions[i];
    std::string effects;
    for (const std::string& e : a.effects) effects += (effects.empty() ? "" : "; ") + e;
    r.html += row({std::to_string(i + 1), a.kind, a.decided_by, optionalFixed(a.started_s, 1),
                   a.decided_by == "skipped" ? "-" : formatFixed(a.measured_s, 1), a.outcome,
                   effects, a.reason});
  }
  r.html += "</table>\n<h2>Events</h2>\n";
  if (events.empty()) {
    r.html += "<p>No faults, pauses or skips.</p>\n";
  } else {
    r.html += kTable + row({"At (s)", "Event", "What"}, true);
    for (const LoggedEvent& e : events) r.html += row({formatFixed(e.run_s, 1), e.kind, e.text});
    r.html += "</table>\n";
  }
  r.html += "<h2>Failures</h2>\n";
  int shown_failures = 0;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const LoggedAction& a = actions[i];
    if (!failed(a)) continue;
    ++shown_failures;
    r.html += "<h3>Action " + std::to_string(i + 1) + ": " + escapeHtml(a.outcome) + "</h3>\n<p>" +
              escapeHtml(a.action) + "</p>\n";
    // The frame it was decided on, and the next one: what the camera saw before and after.
    for (const int seq : {a.frame.value_or(-1), a.frame ? *a.frame + 1 : -1}) {
      const auto f = std::find_if(frames.begin(), frames.end(),
                                  [&](const LoggedFrame& x) { return x.seq == seq; });
      if (seq < 0 || f == frames.end()) continue;
      const QImage picture = frameImage(FrameStore::locate(database, f->folder), 480);
      if (picture.isNull()) {
        r.html += "<p>(frame " + std::to_string(seq) + " is not on disk)</p>\n";
        continue;
      }
      const std::string name =
          "action-" + std::to_string(i + 1) + "-frame-" + std::to_string(seq) + ".png";
      r.images.push_back({name, picture});
      r.html += "<p>" + std::string(seq == *a.frame ? "Before" : "After") + " (frame " +
                std::to_string(seq) + "):</p>\n" + image(name, 480);
    }
  }
  if (shown_failures == 0) r.html += "<p>Every executed action succeeded.</p>\n";
  r.html += "</body></html>\n";
  return r;
}

void writeHtml(const Report& report, const std::filesystem::path& file) {
  std::string html = report.html;
  for (const ReportImage& i : report.images) {
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    i.image.save(&buffer, "PNG");
    const std::string from = "src=\"" + i.name + "\"";
    const std::string to = "src=\"data:image/png;base64," + png.toBase64().toStdString() + "\"";
    for (std::size_t at = html.find(from); at != std::string::npos;
         at = html.find(from, at + to.size())) {
      html.replace(at, from.size(), to);
    }
  }
  std::ofstream out(file, std::ios::binary);
  out << html;
  out.close();
  if (!out) throw HistoryError(file.string() + ": cannot write the report");
}

int writePdf(const Report& report, const std::filesystem::path& file) {
  QTextDocument document;
  for (const ReportImage& i : report.images) {
    document.addResource(QTextDocument::ImageResource, QUrl(QString::fromStdString(i.name)),
                         i.image);
  }
  document.setHtml(QString::fromStdString(report.html));
  QPdfWriter writer(QString::fromStdString(file.string()));
  // At screen resolution the HTML's pixel widths mean on paper what they mean on screen.
  writer.setResolution(96);
  writer.setPageSize(QPageSize(QPageSize::A4));
  writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
  writer.setTitle(QString::fromStdString(report.title));
  writer.setCreator("busboy");
  document.setPageSize(QSizeF(writer.width(), writer.height()));
  document.print(&writer);
  if (!std::filesystem::exists(file) || std::filesystem::file_size(file) == 0) {
    throw HistoryError(file.string() + ": cannot write the report");
  }
  return document.pageCount();
}

}  // namespace busboy
