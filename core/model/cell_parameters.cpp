#include "model/cell_parameters.h"

namespace busboy {

const CellParameters& defaultCell() {
  static const CellParameters cell{};
  return cell;
}

}  // namespace busboy
