// Small builders for items and stacks shared by the model tests.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "model/cell_parameters.h"
#include "model/table_state.h"
#include "model/tableware.h"

namespace busboy::test {

inline Item makeCup(std::string id, double x = 0.0, double y = 0.0) {
  return Item{std::move(id), Kind::Cup, UtensilVariant::None, x, y, 0.0};
}

inline Item makeBowl(std::string id, double x = 0.0, double y = 0.0) {
  return Item{std::move(id), Kind::Bowl, UtensilVariant::None, x, y, 0.0};
}

inline Item makeUtensil(std::string id, double x = 0.0, double y = 0.0, double theta = 0.0,
                        UtensilVariant variant = UtensilVariant::Fork) {
  return Item{std::move(id), Kind::Utensil, variant, x, y, theta};
}

inline Stack makeStack(std::vector<Item> items) { return Stack{std::move(items)}; }

// The design's tableware sizes, which most model tests measure against.
inline const TablewareDimensions& dims() { return defaultCell().tableware; }

}  // namespace busboy::test
