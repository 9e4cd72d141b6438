// Fuzz target: a scene file (model/scene_file.h), the JSON every tool reads with --scene, read
// as loadScene does with the design's cell and again with the second catalogue's (resources/cells).
// A bug: anything but SceneError escaping parseScene, a sanitizer report, or a scene that
// parsed and does not parse again from what serializeScene writes of it (a save would lose it).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "model/cell_file.h"
#include "model/scene_file.h"

namespace {

const busboy::CellParameters& catalogueCell() {
  static const busboy::CellParameters cell =
      busboy::readCellFile(BUSBOY_FUZZ_RESOURCES "/cells/two-cups-and-a-plate.json").cell;
  return cell;
}

void parseAndSave(std::string_view text, const busboy::CellParameters& cell) {
  busboy::SceneDocument doc;
  try {
    doc = busboy::parseScene(text, "fuzz.json", cell);
  } catch (const busboy::SceneError&) {
    return;
  }
  const std::string saved = busboy::serializeScene(doc.state, doc.extras, cell.tableware);
  (void)busboy::parseScene(saved, "fuzz.json (saved)", cell);  // must not throw
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  parseAndSave(text, busboy::defaultCell());
  parseAndSave(text, catalogueCell());
  return 0;
}
