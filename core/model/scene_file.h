// Scene files: the one JSON format every busboy tool reads and writes.
//
//   {"format": "busboy-scene", "version": 1, "units": "m", "table": {"size": [0.78, 0.61]},
//    "items": [{"id": "cup-1", "kind": "cup", "model": "espresso", "x": 0.10, "y": -0.05, "on":
//    null},
//              {"id": "fork-1", "kind": "utensil", "variant": "fork", "x": 0.2, "y": 0.1,
//               "theta": 0.3, "on": "bowl-2"}]}
//
// x, y: centre of the item's footprint in the table frame (metres); theta: a utensil's axis
// (radians); on: the id of the item directly below, or null for an item on the table; model: a
// dish's model in the cell's tableware catalogue (cell_file.h), the first of its kind if absent.
// Loading validates everything and throws SceneError with a message naming the source, the
// field and the value. Fields busboy does not know are kept (and written back on save) and
// reported as warnings, never fatal.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/cell_parameters.h"
#include "model/table_state.h"

namespace busboy {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SceneDocument {
  TableState state;
  std::vector<std::string> warnings;  // fields ignored or defaulted, each naming the field
  // Unknown fields, kept so that a load-save round trip loses nothing: the top-level ones under
  // "scene", each item's under "items" -> id.
  nlohmann::json extras = nlohmann::json::object();
};

inline constexpr std::string_view kSceneFormat = "busboy-scene";
inline constexpr int kSceneVersion = 1;

// `source` names the text in messages (a file path, "<stdin>", ...).
SceneDocument parseScene(std::string_view text, std::string_view source,
                         const CellParameters& cell = defaultCell());
SceneDocument loadScene(const std::filesystem::path& path,
                        const CellParameters& cell = defaultCell());

// A dish's "model" (its catalogue name) is written when `dims` has more than one model of its kind.
nlohmann::json sceneToJson(const TableState& state,
                           const nlohmann::json& extras = nlohmann::json::object(),
                           const TablewareDimensions& dims = defaultCell().tableware);
std::string serializeScene(const TableState& state,
                           const nlohmann::json& extras = nlohmann::json::object(),
                           const TablewareDimensions& dims = defaultCell().tableware);
// Writes atomically (a temporary file renamed over the target); throws SceneError on failure.
void saveScene(const std::filesystem::path& path, const TableState& state,
               const nlohmann::json& extras = nlohmann::json::object(),
               const TablewareDimensions& dims = defaultCell().tableware);

}  // namespace busboy
