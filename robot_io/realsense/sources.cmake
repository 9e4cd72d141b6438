# The RealSense D455 (realsense/): the frame conversion always; the camera through librealsense2
# only where CMake finds it (Intel ships it, Debian does not), else a stand-in that says so.
list(APPEND busboy_robot_io_sources realsense/realsense_frames.cpp)
find_package(realsense2 QUIET)
if(realsense2_FOUND)
  message(STATUS "busboy: librealsense2 ${realsense2_VERSION} found; the live D455 camera is built")
  list(APPEND busboy_robot_io_sources realsense/realsense_camera.cpp)
else()
  message(STATUS "busboy: librealsense2 not found; the live D455 camera is left out")
  list(APPEND busboy_robot_io_sources realsense/realsense_camera_absent.cpp)
endif()
