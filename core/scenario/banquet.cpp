#include "scenario/banquet.h"

namespace busboy {

TableSize banquetTable() { return TableSize{2.4, 0.9}; }

TierSpec banquetSpec() { return TierSpec{20, 20, 20, 12, 3}; }

CellParameters banquetCell(const CellParameters& base) {
  CellParameters cell = base;
  cell.table = banquetTable();
  return cell;
}

TableState generateBanquet(std::uint64_t seed, const CellParameters& base) {
  return generateScene(banquetSpec(), seed, banquetCell(base));
}

}  // namespace busboy
