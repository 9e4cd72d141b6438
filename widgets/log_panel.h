// The Log dock: every message of the engine and the devices with time and severity
// (console/log_book.h holds them and filters), a severity filter, a search, and copy.
#pragma once

#include <vector>

#include <QComboBox>
#include <QLineEdit>
#include <QTableWidget>
#include <QWidget>

#include "log_book.h"

namespace busboy {

class LogPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LogPanel(QWidget* parent = nullptr);
  void add(std::vector<LogEntry> entries);
  const LogBook& book() const { return book_; }
  QTableWidget* table() const { return table_; }
  void setMinimumLevel(LogLevel level);
  void setSearch(const QString& text);
  // The shown rows (the selected ones if any) as text, as Copy puts them on the clipboard.
  QString copyText() const;

 private:
  void rebuild();
  void append(std::size_t index);
  LogLevel minimumLevel() const;

  LogBook book_;
  QComboBox* level_;
  QLineEdit* search_;
  QTableWidget* table_;
  std::vector<std::size_t> shown_;  // book indices of the rows
  std::size_t dropped_seen_ = 0;
};

}  // namespace busboy
