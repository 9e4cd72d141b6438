// The History dock's runs table: a Qt model over HistoryBrowser's shown rows (history/), so
// 10,000 runs cost nothing until a row is drawn, and sorting is the browser's typed sort (a
// click on a header re-sorts the shown rows; the selected runs stay selected).
#pragma once

#include <functional>

#include <QAbstractTableModel>

#include "history_browser.h"

namespace busboy {

class HistoryTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  static constexpr int kRunIdRole = Qt::UserRole + 1;  // a row's run id (qint64)

  explicit HistoryTableModel(HistoryBrowser& browser, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;
  void sort(int column, Qt::SortOrder order = Qt::AscendingOrder) override;

  // Changes the browser's rows (new runs, another filter) by `change`; the table is drawn again.
  void resetWith(const std::function<void()>& change);
  qint64 runId(int row) const;

 private:
  HistoryBrowser& browser_;
};

}  // namespace busboy
