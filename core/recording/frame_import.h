// Turns frames exported by other software into a busboy recording (recording.h): pairs of a
// colour PNG and a 16-bit depth PNG, aligned to colour, as librealsense's rs-convert and the
// RealSense Viewer write them ("<name>_Color_<stamp>.png", "<name>_Depth_<stamp>.png"), with the
// colour stream's intrinsics in librealsense's own field names (width, height, ppx, ppy, fx, fy).
//
// Pairs are made in the order of the names: the n-th colour file with the n-th depth file (the
// two streams' stamps differ by a few ms, so equal names cannot be asked for). A trailing
// number in the colour file's name is its time in milliseconds; without one, frames are 1/fps
// apart. Depth values are converted to millimetres with the depth scale (metres per unit, the
// D455's 0.001 by default).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "model/camera_frame.h"

namespace busboy {

struct FrameImportOptions {
  std::filesystem::path intrinsics;  // JSON with width, height, ppx, ppy, fx, fy
  double depth_scale = 0.001;        // metres per depth unit
  double fps = 30.0;                 // for files without a time in their name
  Eigen::Isometry3d camera_to_table = overheadCameraPose();  // where the camera was, table frame
};

struct FrameImportResult {
  int frames = 0;
  std::vector<std::string> warnings;  // unpaired files, files skipped
};

// The intrinsics file; throws RecordingError naming the file and the field.
CameraIntrinsics readRealsenseIntrinsics(const std::filesystem::path& file);

// Reads `source` and writes the recording `out` (a new or empty folder). Throws RecordingError
// (or FrameError) naming the file and what is wrong: no pairs, an image that does not read, a
// depth image not 16-bit or not the colour's size, intrinsics not of the images' size.
FrameImportResult importFrames(const std::filesystem::path& source,
                               const std::filesystem::path& out, const FrameImportOptions& options);

}  // namespace busboy
