// Tableware kinds and items. An item is one cup, bowl or utensil with its pose on the table.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "common/check.h"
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
  double x = 0.0;  // centre of the footprint in the table frame, metres
  double y = 0.0;
  double theta = 0.0;  // utensils: angle of the long axis from the x axis, radians; dishes: 0
  // Dishes: which of the catalogue's cups or bowls (TablewareDimensions::cups, bowls); 0, the
  // first, unless the scene says otherwise. Utensils: 0.
  int model = 0;

  Vec2 centre() const { return {x, y}; }
  friend bool operator==(const Item&, const Item&) = default;
};

// What an item is, as ids and the console name it: "cup", "bowl", "fork" or "spoon".
std::string_view typeName(const Item& item);

// A dish model of the catalogue: a kind (Cup or Bowl) and an index into its list.
struct DishModel {
  Kind kind = Kind::Cup;
  int model = 0;

  friend bool operator==(const DishModel&, const DishModel&) = default;
};
inline DishModel dishModel(const Item& item) { return {item.kind, item.model}; }

// The radius the paper's stability rule compares (r_a <= r_b): rim radius for dishes, the
// utensil's width for utensils (the paper's r_u).
double stackingRadius(const Item& item, const TablewareDimensions& dims);
// The catalogue's models of a dish kind (cups or bowls); kind must not be Utensil. Inline, with
// the next: the planner's geometry asks for a dish's dimensions hundreds of millions of times
// in an evaluation (out of line, the two calls were 2% of its time).
inline const std::vector<DishDimensions>& dishModels(Kind kind, const TablewareDimensions& dims) {
  BUSBOY_CHECK(kind != Kind::Utensil, "a utensil has no dish models");
  return kind == Kind::Cup ? dims.cups : dims.bowls;
}
// The dimensions of a dish model; throws when the catalogue has no such model.
[[noreturn]] void throwNoSuchDishModel(DishModel dish, const TablewareDimensions& dims);
inline const DishDimensions& dishDimensions(DishModel dish, const TablewareDimensions& dims) {
  const std::vector<DishDimensions>& models = dishModels(dish.kind, dims);
  if (dish.model < 0 || static_cast<std::size_t>(dish.model) >= models.size())
    throwNoSuchDishModel(dish, dims);
  return models[static_cast<std::size_t>(dish.model)];
}
inline const DishDimensions& dishDimensions(const Item& item, const TablewareDimensions& dims) {
  return dishDimensions(dishModel(item), dims);
}
// The model named `name` among the catalogue's dishes of any kind, or nullopt.
std::optional<DishModel> findDishModel(std::string_view name, const TablewareDimensions& dims);
// Every dish model of the catalogue, cups then bowls.
std::vector<DishModel> allDishModels(const TablewareDimensions& dims);
// What the operator calls an item: a dish's model name in the catalogue ("cup", "espresso"), a
// utensil's variant ("fork").
std::string catalogueName(const Item& item, const TablewareDimensions& dims);

}  // namespace busboy
