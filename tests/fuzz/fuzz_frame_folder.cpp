// Fuzz target: a frame folder (perception/rgbd_frame.h) as busboy-detect, the recorded camera and
// the run replay read it: camera.json, color.png and depth.png, from one input in three parts
// (fuzz_support.h: camera.json, then color.png, then depth.png) written into a scratch folder.
// A bug: anything but FrameError escaping readFrame, a frame it returns whose images do not
// match its intrinsics, or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_support.h"
#include "perception/rgbd_frame.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path& dir = busboy::fuzz::scratchDir("frame");
  const std::vector<std::string_view> parts = busboy::fuzz::splitParts(data, size, 3);
  busboy::fuzz::writeFile(dir / "camera.json", parts[0]);
  busboy::fuzz::writeFile(dir / "color.png", parts[1]);
  busboy::fuzz::writeFile(dir / "depth.png", parts[2]);
  try {
    const busboy::RgbdFrame frame = busboy::readFrame(dir);
    const std::size_t pixels = static_cast<std::size_t>(frame.intrinsics.width) *
                               static_cast<std::size_t>(frame.intrinsics.height);
    if (frame.color.size() != 3 * pixels || frame.depth_mm.size() != pixels) std::abort();
  } catch (const busboy::FrameError&) {
  }
  return 0;
}
