// Fuzz target: a cell file (model/cell_file.h), the JSON every tool reads with --cell.
// A bug: anything but CellFileError escaping parseCellFile, a sanitizer report, or a cell that
// parsed and does not parse again from what writeCellFile would write of it.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "model/cell_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  busboy::CellFile cell;
  try {
    cell = busboy::parseCellFile(text, "fuzz.json");
  } catch (const busboy::CellFileError&) {
    return 0;
  }
  const std::string saved = busboy::cellFileToJson(cell).dump(2);
  (void)busboy::parseCellFile(saved, "fuzz.json (saved)");  // must not throw
  return 0;
}
