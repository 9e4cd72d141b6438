#include "model/scene_file.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "common/format.h"
#include "model/scene_validation.h"

namespace busboy {
namespace {

using nlohmann::json;

class SceneReader {
 public:
  explicit SceneReader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw SceneError(std::string(source_) + ": " + field + ": " + what);
  }

  double number(const json& object, const std::string& key, const std::string& field) const {
    if (!object.contains(key)) fail(field, "missing (a number in metres or radians)");
    const json& v = object.at(key);
    if (!v.is_number()) fail(field, "expected a number, got " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(field, "expected a finite number, got " + v.dump());
    return d;
  }

  std::string text(const json& object, const std::string& key, const std::string& field) const {
    if (!object.contains(key)) fail(field, "missing");
    const json& v = object.at(key);
    if (!v.is_string()) fail(field, "expected a string, got " + v.dump());
    return v.get<std::string>();
  }

 private:
  std::string_view source_;
};

const std::set<std::string, std::less<>> kTopFields{"format", "version", "units", "table", "items"};
const std::set<std::string, std::less<>> kItemFields{"id", "kind", "variant", "model",
                                                     "x",  "y",    "theta",   "on"};
// Fields a dish does not use, and one a utensil does not: kept as extras so they are written back.
const std::set<std::string, std::less<>> kUtensilOnlyFields{"variant", "theta"};
const std::set<std::string, std::less<>> kDishOnlyFields{"model"};

// The catalogue's model of a dish named in its "model" field.
int readModel(const json& entry, const std::string& at, Kind kind, const TablewareDimensions& dims,
              const SceneReader& reader) {
  const std::string name = reader.text(entry, "model", at + ".model");
  const std::vector<DishDimensions>& models = dishModels(kind, dims);
  std::string known;
  for (std::size_t m = 0; m < models.size(); ++m) {
    if (models[m].name == name) return static_cast<int>(m);
    known += (known.empty() ? "" : ", ") + models[m].name;
  }
  reader.fail(at + ".model", "no " + std::string(toString(kind)) + " \"" + name +
                                 "\" in the cell's catalogue (it has " + known + ")");
}

TableSize readTable(const json& doc, const SceneReader& reader, const CellParameters& cell,
                    std::vector<std::string>& warnings) {
  if (!doc.contains("table")) {
    warnings.push_back("table: missing; using the default " + formatFixed(cell.table.x, 2) + " x " +
                       formatFixed(cell.table.y, 2) + " m");
    return cell.table;
  }
  const json& table = doc.at("table");
  if (!table.is_object()) reader.fail("table", "expected an object, got " + table.dump());
  if (!table.contains("size")) reader.fail("table.size", "missing ([x, y] in metres)");
  const json& size = table.at("size");
  if (!size.is_array() || size.size() != 2 || !size[0].is_number() || !size[1].is_number()) {
    reader.fail("table.size", "expected [x, y] in metres, got " + size.dump());
  }
  const TableSize result{size[0].get<double>(), size[1].get<double>()};
  if (!(result.x > 0.0 && result.y > 0.0 && std::isfinite(result.x) && std::isfinite(result.y))) {
    reader.fail("table.size", "both sides must be positive, got " + size.dump());
  }
  return result;
}

}  // namespace

SceneDocument parseScene(std::string_view text, std::string_view source,
                         const CellParameters& cell) {
  const SceneReader reader(source);
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw SceneError(std::string(source) + ": malformed JSON at byte " + std::to_string(e.byte) +
                     ": " + e.what());
  } catch (const json::out_of_range& e) {  // a number beyond a double's range, 1e400
    throw SceneError(std::string(source) + ": malformed JSON: " + e.what());
  }
  if (!doc.is_object())
    reader.fail("(document)", std::string("expected a JSON object, got ") + doc.type_name());
  std::vector<std::string> warnings;
  json extras = json::object();
  extras["scene"] = json::object();
  extras["items"] = json::object();

  const std::string format = reader.text(doc, "format", "format");
  if (format != kSceneFormat) {
    reader.fail("format", "expected \"busboy-scene\", got \"" + format + "\"");
  }
  if (!doc.contains("version") || !doc.at("version").is_number_integer()) {
    reader.fail("version", "missing or not an integer (this build reads version 1)");
  }
  // Compared as JSON, so a huge number cannot narrow into 1.
  if (doc.at("version") != kSceneVersion) {
    reader.fail("version", doc.at("version").dump() + " is not a version this build reads (1)");
  }
  if (doc.contains("units")) {
    if (doc.at("units") != "m")
      reader.fail("units", "expected \"m\", got " + doc.at("units").dump());
  } else {
    warnings.push_back("units: missing; assuming metres");
  }
  const TableSize table = readTable(doc, reader, cell, warnings);
  for (const auto& [key, value] : doc.items()) {
    if (!kTopFields.contains(key)) {
      warnings.push_back(key + ": unknown field, kept");
      extras["scene"][key] = value;
    }
  }

  if (!doc.contains("items")) reader.fail("items", "missing (an array of items)");
  const json& items = doc.at("items");
  if (!items.is_array()) reader.fail("items", "expected an array, got " + items.dump());

  std::vector<ParsedItem> parsed;
  parsed.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string at = "items[" + std::to_string(i) + "]";
    const json& entry = items[i];
    if (!entry.is_object()) reader.fail(at, "expected an object, got " + entry.dump());
    ParsedItem p;
    p.index = i;
    p.item.id = reader.text(entry, "id", at + ".id");
    if (p.item.id.empty()) reader.fail(at + ".id", "must not be empty");
    const std::string kind_name = reader.text(entry, "kind", at + ".kind");
    const auto kind = parseKind(kind_name);
    if (!kind) {
      reader.fail(at + ".kind",
                  "unknown kind \"" + kind_name + "\" (expected cup, bowl or utensil)");
    }
    p.item.kind = *kind;
    if (isDish(p.item.kind) && entry.contains("model"))
      p.item.model = readModel(entry, at, p.item.kind, cell.tableware, reader);
    p.item.x = reader.number(entry, "x", at + ".x");
    p.item.y = reader.number(entry, "y", at + ".y");
    if (p.item.kind == Kind::Utensil) {
      if (entry.contains("variant")) {
        const std::string v = reader.text(entry, "variant", at + ".variant");
        const auto variant = parseUtensilVariant(v);
        if (!variant)
          reader.fail(at + ".variant", "unknown variant \"" + v + "\" (expected fork or spoon)");
        p.item.variant = *variant;
      } else {
        warnings.push_back(at + ".variant: missing; assuming fork");
        p.item.variant = UtensilVariant::Fork;
      }
      if (entry.contains("theta")) {
        p.item.theta = wrapAxisAngle(reader.number(entry, "theta", at + ".theta"));
      } else {
        warnings.push_back(at + ".theta: missing; assuming 0");
      }
    } else {
      if (entry.contains("variant"))
        warnings.push_back(at + ".variant: a " + kind_name + " has no variant; ignored, kept");
      if (entry.contains("model") && !isDish(p.item.kind))
        warnings.push_back(at + ".model: a utensil has no model; ignored, kept");
      if (entry.contains("theta")) {
        (void)reader.number(entry, "theta", at + ".theta");
        warnings.push_back(at + ".theta: a " + kind_name + " has no orientation; ignored, kept");
      }
    }
    if (entry.contains("on") && !entry.at("on").is_null()) {
      if (!entry.at("on").is_string()) {
        reader.fail(at + ".on", "expected an item id or null, got " + entry.at("on").dump());
      }
      p.on = entry.at("on").get<std::string>();
    }
    json item_extras = json::object();
    for (const auto& [key, value] : entry.items()) {
      if (!kItemFields.contains(key)) {
        warnings.push_back(at + "." + key + ": unknown field, kept");
        item_extras[key] = value;
      } else if ((isDish(p.item.kind) && kUtensilOnlyFields.contains(key)) ||
                 (!isDish(p.item.kind) && kDishOnlyFields.contains(key))) {
        item_extras[key] = value;
      }
    }
    if (!item_extras.empty()) extras["items"][p.item.id] = item_extras;
    parsed.push_back(std::move(p));
  }

  TableState state = assembleScene(parsed, table, cell, source);
  return SceneDocument{std::move(state), std::move(warnings), std::move(extras)};
}

}  // namespace busboy

namespace busboy {

SceneDocument loadScene(const std::filesystem::path& path, const CellParameters& cell) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path.string() + ": cannot open the scene file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path.string() + ": read error");
  return parseScene(text.str(), path.string(), cell);
}

nlohmann::json sceneToJson(const TableState& state, const nlohmann::json& extras,
                           const TablewareDimensions& dims) {
  using nlohmann::json;
  json doc = json::object();
  doc["format"] = kSceneFormat;
  doc["version"] = kSceneVersion;
  doc["units"] = "m";
  doc["table"] = {{"size", {state.table().x, state.table().y}}};
  json items = json::array();
  for (const Stack& s : state.stacks()) {
    for (std::size_t level = 0; level < s.items.size(); ++level) {
      const Item& it = s.items[level];
      json entry = json::object();
      entry["id"] = it.id;
      entry["kind"] = toString(it.kind);
      if (it.kind == Kind::Utensil) entry["variant"] = toString(it.variant);
      if (isDish(it.kind) && dishModels(it.kind, dims).size() > 1)
        entry["model"] = dishDimensions(it, dims).name;
      entry["x"] = it.x;
      entry["y"] = it.y;
      if (it.kind == Kind::Utensil) entry["theta"] = it.theta;
      entry["on"] = level == 0 ? json(nullptr) : json(s.items[level - 1].id);
      if (extras.contains("items") && extras["items"].contains(it.id)) {
        for (const auto& [key, value] : extras["items"][it.id].items()) {
          if (!entry.contains(key)) entry[key] = value;
        }
      }
      items.push_back(std::move(entry));
    }
  }
  doc["items"] = std::move(items);
  if (extras.contains("scene")) {
    for (const auto& [key, value] : extras["scene"].items()) {
      if (!doc.contains(key)) doc[key] = value;
    }
  }
  return doc;
}

std::string serializeScene(const TableState& state, const nlohmann::json& extras,
                           const TablewareDimensions& dims) {
  return sceneToJson(state, extras, dims).dump(2) + "\n";
}

void saveScene(const std::filesystem::path& path, const TableState& state,
               const nlohmann::json& extras, const TablewareDimensions& dims) {
  if (const auto failed = writeFileAtomically(path, serializeScene(state, extras, dims))) {
    throw SceneError(path.string() + ": " + *failed);
  }
}

}  // namespace busboy
