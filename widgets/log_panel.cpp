#include "log_panel.h"

#include <algorithm>

#include <QApplication>
#include <QClipboard>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QVBoxLayout>

#include "read_only_table.h"

namespace busboy {
namespace {

QColor levelColour(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return QColor(130, 130, 130);
    case LogLevel::Info: return QColor();
    case LogLevel::Warning: return QColor(210, 140, 0);
    case LogLevel::Error: return QColor(220, 50, 50);
  }
  return QColor();
}

}  // namespace

LogPanel::LogPanel(QWidget* parent) : QWidget(parent) {
  level_ = new QComboBox(this);
  for (const LogLevel l : {LogLevel::Debug, LogLevel::Info, LogLevel::Warning, LogLevel::Error}) {
    level_->addItem(QString::fromStdString(std::string(toString(l))), static_cast<int>(l));
  }
  level_->setCurrentIndex(1);
  level_->setToolTip(tr("Show messages of this severity and above"));
  search_ = new QLineEdit(this);
  search_->setPlaceholderText(tr("Search"));
  search_->setClearButtonEnabled(true);
  search_->setToolTip(tr("Show only messages containing this text (case ignored)"));
  auto* copy = new QPushButton(tr("Copy"), this);
  copy->setToolTip(tr("Copy the selected messages, or all shown, to the clipboard"));
  table_ = readOnlyTable({tr("Time"), tr("Severity"), tr("Message")}, tr("Every message of the engine and the devices"), this);
  table_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setWordWrap(false);
  auto* bar = new QHBoxLayout;
  bar->addWidget(level_);
  bar->addWidget(search_, 1);
  bar->addWidget(copy);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(bar);
  layout->addWidget(table_, 1);
  connect(level_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { rebuild(); });
  connect(search_, &QLineEdit::textChanged, this, [this] { rebuild(); });
  connect(copy, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(copyText()); });
}

LogLevel LogPanel::minimumLevel() const { return static_cast<LogLevel>(level_->currentData().toInt()); }

void LogPanel::setMinimumLevel(LogLevel level) { level_->setCurrentIndex(level_->findData(static_cast<int>(level))); }

void LogPanel::setSearch(const QString& text) { search_->setText(text); }

void LogPanel::add(std::vector<LogEntry> entries) {
  const std::string search = search_->text().toStdString();
  for (LogEntry& e : entries) {
    book_.add(std::move(e));
    if (book_.dropped() != dropped_seen_) {
      // The oldest entry went: indices moved, so the rows are rebuilt once at the end.
      continue;
    }
    const std::size_t i = book_.size() - 1;
    if (LogBook::matches(book_.at(i), minimumLevel(), search)) append(i);
  }
  if (book_.dropped() != dropped_seen_) {
    dropped_seen_ = book_.dropped();
    rebuild();
  }
  table_->scrollToBottom();
}

void LogPanel::append(std::size_t index) {
  const LogEntry& e = book_.at(index);
  const int row = table_->rowCount();
  table_->insertRow(row);
  const QColor colour = levelColour(e.level);
  const QStringList cells = {QString::fromStdString(e.time), QString::fromStdString(std::string(toString(e.level))),
                             QString::fromStdString(e.text)};
  for (int c = 0; c < cells.size(); ++c) {
    auto* item = new QTableWidgetItem(cells[c]);
    if (colour.isValid()) item->setForeground(colour);
    table_->setItem(row, c, item);
  }
  shown_.push_back(index);
}

void LogPanel::rebuild() {
  table_->setRowCount(0);
  shown_.clear();
  for (const std::size_t i : book_.filter(minimumLevel(), search_->text().toStdString())) append(i);
}

QString LogPanel::copyText() const {
  std::vector<std::size_t> rows;
  for (const QModelIndex& index : table_->selectionModel()->selectedRows()) rows.push_back(shown_.at(static_cast<std::size_t>(index.row())));
  std::sort(rows.begin(), rows.end());
  return QString::fromStdString(book_.text(rows.empty() ? shown_ : rows));
}

}  // namespace busboy
