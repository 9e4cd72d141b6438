#include "history_table_model.h"

#include <unordered_map>

#include <QBrush>
#include <QColor>

namespace busboy {
namespace {

HistoryColumn columnOf(int section) { return static_cast<HistoryColumn>(section); }

bool isNumber(HistoryColumn c) {
  switch (c) {
    case HistoryColumn::Id:
    case HistoryColumn::Time:
    case HistoryColumn::OpT:
    case HistoryColumn::Trips:
    case HistoryColumn::Binned:
    case HistoryColumn::Failures:
    case HistoryColumn::Actions: return true;
    default: return false;
  }
}

QVariant statusColour(const std::string& status) {
  if (status == "faulted") return QBrush(QColor(210, 60, 60));
  if (status == "aborted") return QBrush(QColor(200, 130, 30));
  if (status == "running") return QBrush(QColor(42, 130, 218));
  if (status == "interrupted") return QBrush(QColor(130, 130, 130));
  return {};
}

}  // namespace

HistoryTableModel::HistoryTableModel(HistoryBrowser& browser, QObject* parent)
    : QAbstractTableModel(parent), browser_(browser) {}

int HistoryTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(browser_.rowCount());
}

int HistoryTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(kHistoryColumnCount);
}

QVariant HistoryTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const RunSummary& run = browser_.row(static_cast<std::size_t>(index.row()));
  const HistoryColumn column = columnOf(index.column());
  switch (role) {
    case Qt::DisplayRole: return QString::fromStdString(cellText(run, column));
    case Qt::TextAlignmentRole:
      return isNumber(column) ? QVariant(Qt::AlignRight | Qt::AlignVCenter)
                              : QVariant(Qt::AlignLeft | Qt::AlignVCenter);
    case Qt::ForegroundRole:
      return column == HistoryColumn::Status ? statusColour(run.status) : QVariant();
    case Qt::ToolTipRole:
      if (column == HistoryColumn::Cell) return QString::fromStdString(run.cell);
      if (column == HistoryColumn::Status && !run.fault.empty())
        return QString::fromStdString(run.fault);
      return {};
    case kRunIdRole: return static_cast<qint64>(run.id);
    default: return {};
  }
}

QVariant HistoryTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole || section < 0 ||
      section >= static_cast<int>(kHistoryColumnCount)) {
    return QAbstractTableModel::headerData(section, orientation, role);
  }
  return QString::fromStdString(std::string(title(columnOf(section))));
}

void HistoryTableModel::sort(int column, Qt::SortOrder order) {
  if (column < 0 || column >= static_cast<int>(kHistoryColumnCount)) return;
  emit layoutAboutToBeChanged({}, QAbstractItemModel::VerticalSortHint);
  // The selection (persistent indices) follows its runs to their new rows.
  const QModelIndexList before = persistentIndexList();
  std::vector<qint64> ids;
  ids.reserve(static_cast<std::size_t>(before.size()));
  for (const QModelIndex& i : before) ids.push_back(runId(i.row()));
  browser_.sortBy(columnOf(column), order == Qt::AscendingOrder);
  std::unordered_map<qint64, int> row_of;
  row_of.reserve(browser_.rowCount());
  for (std::size_t r = 0; r < browser_.rowCount(); ++r)
    row_of.emplace(browser_.row(r).id, static_cast<int>(r));
  QModelIndexList after;
  after.reserve(before.size());
  for (int k = 0; k < before.size(); ++k) {
    const auto it = row_of.find(ids[static_cast<std::size_t>(k)]);
    after.push_back(it == row_of.end() ? QModelIndex() : index(it->second, before[k].column()));
  }
  changePersistentIndexList(before, after);
  emit layoutChanged({}, QAbstractItemModel::VerticalSortHint);
}

void HistoryTableModel::resetWith(const std::function<void()>& change) {
  beginResetModel();
  change();
  endResetModel();
}

qint64 HistoryTableModel::runId(int row) const {
  if (row < 0 || row >= rowCount()) return 0;
  return browser_.row(static_cast<std::size_t>(row)).id;
}

}  // namespace busboy
