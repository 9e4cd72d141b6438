// Fuzz target: a recording's index, DIR/recording.json (recording/recording.h), as busboy
// --camera recording:DIR and busboy-frames info read it. The scratch recording holds the folders
// frame-000000 and frame-000001 so that entries naming them get past the folder check.
// A bug: anything but RecordingError escaping readRecording, an index it returns with a folder
// outside the recording or times going back, or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz_support.h"
#include "recording/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = busboy::fuzz::scratchDir("recording") / "recording";
    fs::create_directories(d / "frame-000000");
    fs::create_directories(d / "frame-000001");
    return d;
  }();
  busboy::fuzz::writeFile(dir / "recording.json",
                          std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const busboy::RecordingIndex index = busboy::readRecording(dir);
    double last = 0.0;
    for (std::size_t i = 0; i < index.frames.size(); ++i) {
      if (!fs::is_directory(index.folderOf(i))) std::abort();
      if (i > 0 && index.frames[i].t < last) std::abort();
      last = index.frames[i].t;
    }
  } catch (const busboy::RecordingError&) {
  }
  return 0;
}
