// The Log dock: every message of the engine and the devices with time and severity
// (console/log_book.h holds them, bounded, and filters), a severity filter, a search, and copy.
// The table is a view over the book (LogRows), not a widget item per cell: a long shift's
// thousands of messages cost their text and an index each, and adding one re-measures nothing.
#pragma once

#include <vector>

#include <QAbstractTableModel>
#include <QComboBox>
#include <QLineEdit>
#include <QTableView>
#include <QWidget>

#include "log_book.h"

namespace busboy {

// The shown entries of a log book (their indices in it, oldest first) as the table's rows:
// time, severity, message; the severity's colour as the foreground.
class LogRows : public QAbstractTableModel {
  Q_OBJECT

 public:
  LogRows(const LogBook& book, QObject* parent) : QAbstractTableModel(parent), book_(book) {}
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  // Appends the book's entry `index` as the last row.
  void append(std::size_t index);
  // Replaces every row (the filter changed, or the book dropped its oldest entries).
  void reset(std::vector<std::size_t> indices);
  const std::vector<std::size_t>& shown() const { return shown_; }

 private:
  const LogBook& book_;
  std::vector<std::size_t> shown_;
};

class LogPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LogPanel(QWidget* parent = nullptr);
  void add(std::vector<LogEntry> entries);
  const LogBook& book() const { return book_; }
  QTableView* table() const { return table_; }
  void setMinimumLevel(LogLevel level);
  void setSearch(const QString& text);
  // The shown rows (the selected ones if any) as text, as Copy puts them on the clipboard.
  QString copyText() const;

 private:
  void rebuild();
  LogLevel minimumLevel() const;

  LogBook book_;
  QComboBox* level_;
  QLineEdit* search_;
  LogRows* rows_;
  QTableView* table_;
  std::size_t dropped_seen_ = 0;
};

}  // namespace busboy
