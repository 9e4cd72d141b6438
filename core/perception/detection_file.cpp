#include "perception/detection_file.h"

#include <nlohmann/json.hpp>

#include "model/scene_file.h"

namespace busboy {
namespace {

using nlohmann::json;

[[noreturn]] void fail(std::string_view source, const std::string& field, const std::string& why) {
  throw SceneError(std::string(source) + ": " + field + ": " + why);
}

double number(const json& j, const char* key, std::string_view source, const std::string& at) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) fail(source, at + "." + key, "expected a number");
  return it->get<double>();
}

double optionalNumber(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

Item itemOf(const json& j, std::string_view source, const std::string& at,
            const TablewareDimensions& dims) {
  Item it;
  if (!j.contains("id") || !j["id"].is_string()) fail(source, at + ".id", "expected a string");
  it.id = j["id"].get<std::string>();
  const std::optional<Kind> kind = j.contains("kind") && j["kind"].is_string()
                                       ? parseKind(j["kind"].get<std::string>())
                                       : std::nullopt;
  if (!kind) fail(source, at + ".kind", "expected cup, bowl or utensil");
  it.kind = *kind;
  if (it.kind == Kind::Utensil) {
    const std::optional<UtensilVariant> v =
        j.contains("variant") && j["variant"].is_string()
            ? parseUtensilVariant(j["variant"].get<std::string>())
            : std::nullopt;
    if (!v) fail(source, at + ".variant", "expected fork or spoon");
    it.variant = *v;
    it.theta = number(j, "theta", source, at);
  } else if (j.contains("model_index")) {
    if (!j["model_index"].is_number_integer() || j["model_index"].get<int>() < 0)
      fail(source, at + ".model_index", "expected a whole number");
    it.model = j["model_index"].get<int>();
  } else if (j.contains("model")) {
    const std::optional<DishModel> model =
        j["model"].is_string() ? findDishModel(j["model"].get<std::string>(), dims) : std::nullopt;
    if (!model || model->kind != it.kind)
      fail(source, at + ".model",
           "expected a " + std::string(toString(it.kind)) + " of the cell's catalogue");
    it.model = model->model;
  }
  it.x = number(j, "x", source, at);
  it.y = number(j, "y", source, at);
  return it;
}

}  // namespace

std::string detectionToText(const Detection& detection, const TablewareDimensions& dims) {
  json extras = {{"items", json::object()}, {"scene", json::object()}};
  for (const DetectedItem& d : detection.items) {
    json e = {{"confidence", d.confidence},
              {"variant_confidence", d.variant_confidence},
              {"radius", d.radius},
              {"visible_length", d.visible_length}};
    if (d.grasp_point)
      e["grasp_point"] = {d.grasp_point->x(), d.grasp_point->y(), d.grasp_point->z()};
    // The model's index as well as its name, so that a log read without the cell loses nothing.
    if (isDish(d.item.kind) && d.item.model != 0) e["model_index"] = d.item.model;
    extras["items"][d.item.id] = std::move(e);
  }
  json blobs = json::array();
  for (const UnexplainedBlob& b : detection.unexplained) {
    blobs.push_back({{"centre", {b.centre.x(), b.centre.y()}},
                     {"top", b.top},
                     {"area", b.area},
                     {"description", b.description}});
  }
  extras["scene"]["unexplained"] = std::move(blobs);
  return sceneToJson(detection.state, extras, dims).dump() + "\n";
}

Detection detectionFromText(std::string_view text, std::string_view source,
                            const TablewareDimensions& dims) {
  const json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) fail(source, "detection", "not JSON");
  if (doc.value("format", "") != kSceneFormat) fail(source, "format", "expected \"busboy-scene\"");
  TableSize table;
  if (doc.contains("table") && doc["table"].contains("size") && doc["table"]["size"].is_array() &&
      doc["table"]["size"].size() == 2) {
    table = {doc["table"]["size"][0].get<double>(), doc["table"]["size"][1].get<double>()};
  }
  if (!doc.contains("items") || !doc["items"].is_array()) fail(source, "items", "expected a list");
  // The writer lists each stack bottom to top, so an item "on" another follows it.
  std::vector<Stack> stacks;
  Detection out;
  for (std::size_t i = 0; i < doc["items"].size(); ++i) {
    const json& j = doc["items"][i];
    const std::string at = "items[" + std::to_string(i) + "]";
    DetectedItem d;
    d.item = itemOf(j, source, at, dims);
    d.confidence = optionalNumber(j, "confidence");
    d.variant_confidence = optionalNumber(j, "variant_confidence");
    d.radius = optionalNumber(j, "radius");
    d.visible_length = optionalNumber(j, "visible_length");
    if (j.contains("grasp_point") && j["grasp_point"].is_array() && j["grasp_point"].size() == 3) {
      d.grasp_point =
          Eigen::Vector3d(j["grasp_point"][0].get<double>(), j["grasp_point"][1].get<double>(),
                          j["grasp_point"][2].get<double>());
    }
    const json on = j.value("on", json(nullptr));
    if (on.is_null()) {
      stacks.push_back(Stack{{d.item}});
    } else if (on.is_string() && !stacks.empty() &&
               stacks.back().top().id == on.get<std::string>()) {
      stacks.back().items.push_back(d.item);
    } else {
      fail(source, at + ".on", "expected null or the id of the item listed just before it");
    }
    out.items.push_back(std::move(d));
  }
  try {
    out.state = TableState(table, std::move(stacks), dims);
  } catch (const std::exception& e) {
    fail(source, "items", e.what());
  }
  for (const json& b : doc.value("unexplained", json::array())) {
    UnexplainedBlob blob;
    if (b.contains("centre") && b["centre"].is_array() && b["centre"].size() == 2) {
      blob.centre = {b["centre"][0].get<double>(), b["centre"][1].get<double>()};
    }
    blob.top = optionalNumber(b, "top");
    blob.area = optionalNumber(b, "area");
    blob.description = b.value("description", "");
    out.unexplained.push_back(std::move(blob));
  }
  return out;
}

}  // namespace busboy
