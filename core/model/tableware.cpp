#include "model/tableware.h"

#include <string>

#include "common/check.h"

namespace busboy {

std::string_view toString(Kind kind) {
  switch (kind) {
    case Kind::Cup: return "cup";
    case Kind::Bowl: return "bowl";
    case Kind::Utensil: return "utensil";
  }
  return "unknown";
}

std::string_view toString(UtensilVariant variant) {
  switch (variant) {
    case UtensilVariant::None: return "none";
    case UtensilVariant::Fork: return "fork";
    case UtensilVariant::Spoon: return "spoon";
  }
  return "unknown";
}

std::string_view typeName(const Item& item) {
  return item.kind == Kind::Utensil ? toString(item.variant) : toString(item.kind);
}

std::optional<Kind> parseKind(std::string_view name) {
  if (name == "cup") return Kind::Cup;
  if (name == "bowl") return Kind::Bowl;
  if (name == "utensil") return Kind::Utensil;
  return std::nullopt;
}

std::optional<UtensilVariant> parseUtensilVariant(std::string_view name) {
  if (name == "fork") return UtensilVariant::Fork;
  if (name == "spoon") return UtensilVariant::Spoon;
  return std::nullopt;
}

double stackingRadius(const Item& item, const TablewareDimensions& dims) {
  if (item.kind == Kind::Utensil) return dims.utensil.width;
  return dishDimensions(item, dims).rim_radius;
}

void throwNoSuchDishModel(DishModel dish, const TablewareDimensions& dims) {
  const std::size_t models = dishModels(dish.kind, dims).size();
  throwInternalError("dish.model < models.size()", __FILE__, __LINE__,
                     "the catalogue has " + std::to_string(models) + " " +
                         std::string(toString(dish.kind)) + " model(s); there is no model " +
                         std::to_string(dish.model));
}

std::optional<DishModel> findDishModel(std::string_view name, const TablewareDimensions& dims) {
  for (const DishModel d : allDishModels(dims)) {
    if (dishDimensions(d, dims).name == name) return d;
  }
  return std::nullopt;
}

std::string catalogueName(const Item& item, const TablewareDimensions& dims) {
  return isDish(item.kind) ? dishDimensions(item, dims).name : std::string(typeName(item));
}

std::vector<DishModel> allDishModels(const TablewareDimensions& dims) {
  std::vector<DishModel> out;
  out.reserve(dims.cups.size() + dims.bowls.size());
  for (int m = 0; m < static_cast<int>(dims.cups.size()); ++m) out.push_back({Kind::Cup, m});
  for (int m = 0; m < static_cast<int>(dims.bowls.size()); ++m) out.push_back({Kind::Bowl, m});
  return out;
}

}  // namespace busboy
