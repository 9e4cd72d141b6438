#include "model/tableware.h"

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

double stackingRadius(Kind kind, const TablewareDimensions& dims) {
  switch (kind) {
    case Kind::Cup: return dims.cup.rim_radius;
    case Kind::Bowl: return dims.bowl.rim_radius;
    case Kind::Utensil: return dims.utensil.width;
  }
  return 0.0;
}

const DishDimensions& dishDimensions(Kind kind, const TablewareDimensions& dims) {
  BUSBOY_CHECK(kind != Kind::Utensil, "a utensil has no dish dimensions");
  return kind == Kind::Cup ? dims.cup : dims.bowl;
}

}  // namespace busboy
