#include "log_panel.h"

#include <algorithm>

#include <QApplication>
#include <QClipboard>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QVBoxLayout>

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
  rows_ = new LogRows(book_, this);
  table_ = new QTableView(this);
  table_->setModel(rows_);
  table_->setToolTip(tr("Every message of the engine and the devices"));
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setWordWrap(false);
  // Widths from the font, once: measuring the contents would read every row on every message.
  const QFontMetrics metrics = table_->fontMetrics();
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  table_->horizontalHeader()->resizeSection(0, metrics.horizontalAdvance("00:00:00.000") + 16);
  table_->horizontalHeader()->resizeSection(1, metrics.horizontalAdvance("warning") + 24);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setDefaultSectionSize(metrics.height() + 6);
  auto* bar = new QHBoxLayout;
  bar->addWidget(level_);
  bar->addWidget(search_, 1);
  bar->addWidget(copy);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(bar);
  layout->addWidget(table_, 1);
  connect(level_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { rebuild(); });
  connect(search_, &QLineEdit::textChanged, this, [this] { rebuild(); });
  connect(copy, &QPushButton::clicked, this,
          [this] { QApplication::clipboard()->setText(copyText()); });
}

LogLevel LogPanel::minimumLevel() const {
  return static_cast<LogLevel>(level_->currentData().toInt());
}

void LogPanel::setMinimumLevel(LogLevel level) {
  level_->setCurrentIndex(level_->findData(static_cast<int>(level)));
}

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
    if (LogBook::matches(book_.at(i), minimumLevel(), search)) rows_->append(i);
  }
  if (book_.dropped() != dropped_seen_) {
    dropped_seen_ = book_.dropped();
    rebuild();
  }
  table_->scrollToBottom();
}

void LogPanel::rebuild() {
  rows_->reset(book_.filter(minimumLevel(), search_->text().toStdString()));
}

QString LogPanel::copyText() const {
  std::vector<std::size_t> rows;
  for (const QModelIndex& index : table_->selectionModel()->selectedRows()) {
    rows.push_back(rows_->shown().at(static_cast<std::size_t>(index.row())));
  }
  std::sort(rows.begin(), rows.end());
  return QString::fromStdString(book_.text(rows.empty() ? rows_->shown() : rows));
}

int LogRows::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(shown_.size());
}

int LogRows::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : 3; }

QVariant LogRows::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() < 0 || static_cast<std::size_t>(index.row()) >= shown_.size())
    return {};
  const LogEntry& e = book_.at(shown_[static_cast<std::size_t>(index.row())]);
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case 0: return QString::fromStdString(e.time);
      case 1: return QString::fromStdString(std::string(toString(e.level)));
      default: return QString::fromStdString(e.text);
    }
  }
  if (role == Qt::ForegroundRole) {
    const QColor colour = levelColour(e.level);
    return colour.isValid() ? QVariant(colour) : QVariant();
  }
  if (role == Qt::ToolTipRole && index.column() == 2) return QString::fromStdString(e.text);
  return {};
}

QVariant LogRows::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case 0: return tr("Time");
    case 1: return tr("Severity");
    case 2: return tr("Message");
    default: return {};
  }
}

void LogRows::append(std::size_t index) {
  const int row = static_cast<int>(shown_.size());
  beginInsertRows({}, row, row);
  shown_.push_back(index);
  endInsertRows();
}

void LogRows::reset(std::vector<std::size_t> indices) {
  beginResetModel();
  shown_ = std::move(indices);
  endResetModel();
}

}  // namespace busboy
