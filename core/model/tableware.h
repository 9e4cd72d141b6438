// Tableware kinds and items. An item is one cup, bowl or utensil with its pose on the table.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "model/cell_parameters.h"

namespace busboy {

enum class Kind { Cup, Bowl, Utensil };
enum class UtensilVariant { None, Fork, Spoon };

std::string_view toString(Kind kind);
std::string_view toString(UtensilVariant variant);
// "cup", "bowl", "utensil"; nullopt for anything else.
std::optional<Kind> parseKind(std::string_view name);
// "fork", "spoon"; nullopt for anything else.
std::optional<UtensilVariant> parseUtensilVariant(std::string_view name);

inline bool isDish(Kind kind) { return kind != Kind::Utensil; }

struct Item {
  std::string id;
  Kind kind = Kind::Cup;
  UtensilVariant variant = UtensilVariant::None;  // Fork or Spoon for utensils, None otherwise
  double x = 0.0;      // centre of the footprint in the table frame, metres
  double y = 0.0;
  double theta = 0.0;  // utensils: angle of the long axis from the x axis, radians; dishes: 0

  Vec2 centre() const { return {x, y}; }
  friend bool operator==(const Item&, const Item&) = default;
};

// What an item is, as ids and the console name it: "cup", "bowl", "fork" or "spoon".
std::string_view typeName(const Item& item);

// The radius the paper's stability rule compares (r_a <= r_b): rim radius for dishes, the
// utensil's width for utensils (the paper's r_u).
double stackingRadius(Kind kind, const TablewareDimensions& dims);
// The dimensions of a dish kind; kind must not be Utensil.
const DishDimensions& dishDimensions(Kind kind, const TablewareDimensions& dims);

}  // namespace busboy
