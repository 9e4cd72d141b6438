#include "history_panel.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMessageBox>
#include <QSplitter>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "history_csv.h"
#include "run_log.h"

namespace busboy {
namespace {

QString runList(const std::vector<std::int64_t>& ids) {
  QStringList names;
  for (std::size_t i = 0; i < ids.size() && i < 10; ++i) names << QString::number(ids[i]);
  if (ids.size() > 10) names << "...";
  return names.join(", ");
}

}  // namespace

HistoryPanel::HistoryPanel(QWidget* parent)
    : QWidget(parent),
      filters_(new HistoryFilterBar(this)),
      model_(new HistoryTableModel(browser_, this)),
      table_(new QTableView(this)),
      charts_(new HistoryChartViews(this)),
      status_(new QLabel(this)) {
  setObjectName("historyPanel");
  table_->setObjectName("historyTable");
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  table_->verticalHeader()->setVisible(false);
  // Fixed row heights and column widths: nothing measures 10,000 rows.
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  table_->horizontalHeader()->setStretchLastSection(true);
  const int digit = table_->fontMetrics().horizontalAdvance('0');
  const int widths[kHistoryColumnCount] = {7, 20, 12, 7, 18, 10, 7, 10, 9, 6, 6, 7, 8, 8};
  for (std::size_t c = 0; c < kHistoryColumnCount; ++c)
    table_->setColumnWidth(static_cast<int>(c), widths[c] * digit);
  table_->horizontalHeader()->setSortIndicator(static_cast<int>(HistoryColumn::Id),
                                               Qt::DescendingOrder);
  table_->setSortingEnabled(true);
  table_->setToolTip(tr(
      "Every run of the run log; click a header to sort, select runs to compare, export or delete"));
  status_->setObjectName("historyStatus");
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  status_->setMinimumWidth(1);  // a long hover text is clipped, never widens the dock

  const auto make = [this](const QString& text, const QString& name, const QString& tip) {
    auto* b = new QPushButton(text, this);
    b->setObjectName(name);
    b->setToolTip(tip);
    buttons_.push_back(b);
    return b;
  };
  QPushButton* refresh = make(tr("Refresh"), "historyRefresh",
                              tr("Read the run log again (busboy-eval may have added runs)"));
  QPushButton* compare = make(tr("Compare"), "historyCompare",
                              tr("The selected runs side by side (2 to %1)").arg(kMostCompared));
  QPushButton* replay =
      make(tr("Replay"), "historyReplay", tr("Step through the selected run as it was recorded"));
  QPushButton* report =
      make(tr("Report..."), "historyReport",
           tr("The selected run, or the shown runs, as an HTML and a PDF report"));
  QPushButton* csv = make(tr("Export CSV..."), "historyExport",
                          tr("Write the shown runs (the filter's) to a CSV file"));
  QPushButton* remove = make(tr("Delete..."), "historyDelete",
                             tr("Delete the selected runs with their actions, events and frames"));

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(table_);
  split->addWidget(charts_);
  split->setStretchFactor(0, 5);
  split->setStretchFactor(1, 6);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : buttons_) buttons->addWidget(b);
  // The status line gives way first when the dock is narrow.
  status_->setMinimumWidth(0);
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  buttons->addWidget(status_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(filters_);
  layout->addWidget(split, 1);
  layout->addLayout(buttons);

  dialogs_.confirm = [this](const QString& question) {
    return QMessageBox::question(this, tr("Delete runs"), question,
                                 QMessageBox::Yes | QMessageBox::Cancel,
                                 QMessageBox::Cancel) == QMessageBox::Yes;
  };
  dialogs_.save_file = [this] {
    return QFileDialog::getSaveFileName(this, tr("Export the shown runs"), "runs.csv",
                                        tr("CSV files (*.csv)"));
  };
  dialogs_.warn = [this](const QString& message) {
    QMessageBox::warning(this, tr("History"), message);
  };

  connect(filters_, &HistoryFilterBar::changed, this, [this] { applyFilter(); });
  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          [this] { updateButtons(); });
  connect(table_, &QTableView::doubleClicked, this,
          [this](const QModelIndex& i) { emit replayRequested(model_->runId(i.row())); });
  connect(charts_, &HistoryChartViews::hovered, this, [this](const QString& text) {
    if (text.isEmpty()) {
      showCounts();
    } else {
      status_->setText(text);
    }
  });
  connect(&watcher_, &QFutureWatcher<Loaded>::finished, this,
          [this] { showLoaded(watcher_.result()); });
  connect(refresh, &QPushButton::clicked, this, [this] { reload(); });
  connect(compare, &QPushButton::clicked, this, [this] { compareSelected(); });
  connect(replay, &QPushButton::clicked, this, [this] {
    const std::vector<std::int64_t> ids = selectedRuns();
    if (ids.size() == 1) emit replayRequested(ids.front());
  });
  connect(csv, &QPushButton::clicked, this, [this] {
    const QString path = dialogs_.save_file();
    if (!path.isEmpty()) exportCsv(path);
  });
  connect(remove, &QPushButton::clicked, this, [this] { deleteSelected(); });
  connect(report, &QPushButton::clicked, this, &HistoryPanel::reportRequested);
  redrawCharts();
  updateButtons();
  showCounts();
}

HistoryPanel::~HistoryPanel() { watcher_.waitForFinished(); }

QPushButton* HistoryPanel::button(const QString& object_name) const {
  for (QPushButton* b : buttons_) {
    if (b->objectName() == object_name) return b;
  }
  return nullptr;
}

void HistoryPanel::setDialogs(HistoryDialogs dialogs) { dialogs_ = std::move(dialogs); }

void HistoryPanel::setDatabase(const std::filesystem::path& path) {
  database_ = path;
  history_.reset();
  reload();
}

void HistoryPanel::reload() {
  if (database_.empty()) {
    load_error_ = tr("No run log: the console was started without a database.");
    showCounts();
    return;
  }
  if (loading_) {
    reload_pending_ = true;
    return;
  }
  loading_ = true;
  const std::filesystem::path path = database_;
  // The worker's own connection, opened and closed on its thread.
  watcher_.setFuture(QtConcurrent::run([path] {
    Loaded loaded;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      loaded.missing = true;
      return loaded;
    }
    try {
      const RunHistory reader(path);
      loaded.runs = reader.readRuns();
    } catch (const std::exception& e) {
      loaded.error = e.what();
    }
    return loaded;
  }));
}

void HistoryPanel::showLoaded(Loaded loaded) {
  loading_ = false;
  load_error_ = QString::fromStdString(loaded.error);
  if (loaded.missing)
    load_error_ = tr("No runs yet in %1.").arg(QString::fromStdString(database_.string()));
  if (loaded.error.empty()) {
    const std::vector<std::int64_t> selected = selectedRuns();
    model_->resetWith([&] { browser_.setRuns(std::move(loaded.runs)); });
    filters_->setChoices(browser_.choices());  // may fall back to "any": applyFilter follows
    redrawCharts();
    selectRuns(selected);
  }
  updateButtons();
  showCounts();
  emit reloaded();
  if (std::exchange(reload_pending_, false)) reload();
}

void HistoryPanel::applyFilter() {
  const std::vector<std::int64_t> selected = selectedRuns();
  model_->resetWith([&] { browser_.setFilter(filters_->filter()); });
  redrawCharts();
  selectRuns(selected);
  updateButtons();
  showCounts();
}

void HistoryPanel::redrawCharts() { charts_->draw(browser_.charts(), browser_.choices().policies); }

std::vector<std::int64_t> HistoryPanel::selectedRuns() const {
  std::vector<int> rows;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows()) rows.push_back(i.row());
  std::sort(rows.begin(), rows.end());
  std::vector<std::int64_t> ids;
  ids.reserve(rows.size());
  for (const int r : rows) ids.push_back(model_->runId(r));
  return ids;
}

void HistoryPanel::selectRuns(const std::vector<std::int64_t>& ids) {
  table_->selectionModel()->clearSelection();
  if (ids.empty()) return;
  std::unordered_map<std::int64_t, int> row_of;
  for (std::size_t r = 0; r < browser_.rowCount(); ++r)
    row_of.emplace(browser_.row(r).id, static_cast<int>(r));
  std::vector<int> rows;
  for (const std::int64_t id : ids) {
    if (const auto it = row_of.find(id); it != row_of.end()) rows.push_back(it->second);
  }
  std::sort(rows.begin(), rows.end());
  // Consecutive rows as one range: selecting 10,000 runs is one range, not 10,000.
  QItemSelection selection;
  for (std::size_t b = 0; b < rows.size();) {
    std::size_t e = b;
    while (e + 1 < rows.size() && rows[e + 1] == rows[e] + 1) ++e;
    selection.select(model_->index(rows[b], 0),
                     model_->index(rows[e], static_cast<int>(kHistoryColumnCount) - 1));
    b = e + 1;
  }
  table_->selectionModel()->select(selection,
                                   QItemSelectionModel::Select | QItemSelectionModel::Rows);
}

void HistoryPanel::updateButtons() {
  const std::size_t selected =
      static_cast<std::size_t>(table_->selectionModel()->selectedRows().size());
  button("historyRefresh")->setEnabled(!database_.empty());
  button("historyCompare")->setEnabled(selected >= 2 && selected <= kMostCompared);
  button("historyReplay")->setEnabled(selected == 1);
  button("historyExport")->setEnabled(browser_.rowCount() > 0);
  button("historyReport")->setEnabled(browser_.rowCount() > 0);
  button("historyDelete")->setEnabled(selected > 0);
}

void HistoryPanel::showCounts() {
  if (!load_error_.isEmpty()) {
    status_->setText(load_error_);
    return;
  }
  const HistoryCharts& c = browser_.charts();
  QString text = tr("%1 of %2 runs shown").arg(browser_.rowCount()).arg(browser_.runs().size());
  if (c.without_figures > 0)
    text += tr("; %1 without figures (running or interrupted) not charted").arg(c.without_figures);
  status_->setText(text);
}

RunHistory* HistoryPanel::history() {
  if (!history_ && !database_.empty()) history_ = std::make_unique<RunHistory>(database_);
  return history_.get();
}

HistoryCompareDialog* HistoryPanel::compareSelected() {
  const std::vector<std::int64_t> ids = selectedRuns();
  if (ids.size() < 2 || ids.size() > static_cast<std::size_t>(kMostCompared)) {
    status_->setText(tr("Select 2 to %1 runs to compare").arg(kMostCompared));
    return nullptr;
  }
  try {
    RunHistory* h = history();
    if (!h) return nullptr;
    auto* dialog = new HistoryCompareDialog(compareRuns(h->readDetails(ids)), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
    return dialog;
  } catch (const std::exception& e) {
    dialogs_.warn(QString::fromStdString(e.what()));
    return nullptr;
  }
}

bool HistoryPanel::exportCsv(const QString& path) {
  try {
    exportRunsCsv(path.toStdString(), browser_.runs(), browser_.rows());
  } catch (const HistoryError& e) {
    dialogs_.warn(QString::fromStdString(e.what()));
    return false;
  }
  status_->setText(tr("%1 runs written to %2").arg(browser_.rowCount()).arg(path));
  return true;
}

bool HistoryPanel::deleteSelected() {
  const std::vector<std::int64_t> ids = selectedRuns();
  if (ids.empty()) return false;
  const QString question =
      ids.size() == 1
          ? tr("Delete run %1 with its actions, events and frames? This cannot be undone.")
                .arg(ids.front())
          : tr("Delete %1 runs (%2) with their actions, events and frames? This cannot be undone.")
                .arg(ids.size())
                .arg(runList(ids));
  if (!dialogs_.confirm(question)) return false;
  DeletedRuns deleted;
  try {
    RunHistory* h = history();
    if (!h) return false;
    deleted = h->deleteRuns(ids);
  } catch (const std::exception& e) {
    dialogs_.warn(QString::fromStdString(e.what()));
    return false;
  }
  // Gone from the table at once; the reload that follows brings whatever else changed.
  const std::unordered_set<std::int64_t> gone(ids.begin(), ids.end());
  std::vector<RunSummary> kept;
  kept.reserve(browser_.runs().size());
  for (const RunSummary& r : browser_.runs()) {
    if (!gone.count(r.id)) kept.push_back(r);
  }
  model_->resetWith([&] { browser_.setRuns(std::move(kept)); });
  redrawCharts();
  updateButtons();
  status_->setText(tr("Deleted %1 runs, %2 actions, %3 frames")
                       .arg(deleted.runs)
                       .arg(deleted.actions)
                       .arg(deleted.frames));
  if (!deleted.problems.empty()) {
    dialogs_.warn(tr("Some frame folders could not be removed:\n%1")
                      .arg(QString::fromStdString(deleted.problems.front())));
  }
  reload();
  return true;
}

}  // namespace busboy
