// This build has no librealsense2: the camera is refused with how to get it.
#include "realsense/realsense_camera.h"

namespace busboy {

bool realsenseAvailable() { return false; }

Result<std::shared_ptr<Camera>> openRealsenseCamera(const RealsenseOptions&) {
  return Result<std::shared_ptr<Camera>>::refused(
      "this busboy was built without librealsense2: install Intel's librealsense2-dev and rebuild "
      "(CMake finds it as realsense2)");
}

}  // namespace busboy
