// The structural checks of a scene, shared by the scene-file loader (which reports them with
// the field and value) and anything else that builds a state from outside data.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/cell_parameters.h"
#include "model/table_state.h"

namespace busboy {

struct ParsedItem {
  std::size_t index = 0;  // position in the file's "items" array, for messages
  Item item;
  std::optional<std::string> on;  // id of the item directly below
};

// Links items into stacks through `on` and checks: unique ids, `on` naming an existing item,
// no loops, at most one item directly on another, stable stacks, stacked items centred within
// their support's rim, every footprint on the table, and no overlap between different stacks.
// Throws SceneError("<source>: items[i]...: ...") on the first violation.
TableState assembleScene(const std::vector<ParsedItem>& items, const TableSize& table,
                         const CellParameters& cell, std::string_view source);

}  // namespace busboy
