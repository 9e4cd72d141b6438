// busboy-frames: recordings in and out (frame_import.h, recording.h).
#include <iostream>

#include "cli/build_info.h"
#include "common/format.h"
#include "frames/frames_options.h"
#include "perception/rgbd_frame.h"
#include "recording/frame_import.h"
#include "recording/recording.h"

int main(int argc, char** argv) {
  using namespace busboy;
  const FramesParse parse = parseFramesOptions(std::vector<std::string>(argv + 1, argv + argc));
  if (parse.options.help) {
    std::cout << framesHelpText();
    return 0;
  }
  if (parse.options.version) {
    std::cout << cli::versionText("busboy-frames");
    return 0;
  }
  if (!parse.error.empty()) {
    std::cerr << "busboy-frames: " << parse.error << "\n";
    return 2;
  }
  const FramesOptions& o = parse.options;
  try {
    if (o.command == "import") {
      FrameImportOptions options;
      options.intrinsics = *o.intrinsics;
      options.depth_scale = o.depth_scale;
      options.fps = o.fps;
      const FrameImportResult r = importFrames(o.source, *o.out, options);
      for (const std::string& w : r.warnings) std::cerr << "busboy-frames: " << w << "\n";
      std::cout << "busboy-frames: " << r.frames << " frames imported into " << *o.out << "\n";
      return 0;
    }
    const RecordingIndex index = readRecording(o.source);
    for (const std::string& w : index.warnings) std::cerr << "busboy-frames: " << w << "\n";
    std::cout << o.source << ": " << index.frames.size() << " frames";
    if (!index.frames.empty()) {
      const RgbdFrame first = readFrame(index.folderOf(0));
      std::cout << " over " << formatFixed(index.frames.back().t, 3) << " s, "
                << first.intrinsics.width << "x" << first.intrinsics.height << ", fx "
                << formatFixed(first.intrinsics.fx, 1) << " fy "
                << formatFixed(first.intrinsics.fy, 1);
    }
    std::cout << "\n";
    for (const RecordingEntry& e : index.frames)
      std::cout << "  " << e.folder << "  t " << formatFixed(e.t, 3) << " s\n";
  } catch (const std::exception& e) {
    std::cerr << "busboy-frames: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
