# busboy::robot_io — the real devices' protocols, Qt-free: RTDE packages and client (rtde/), the
# dashboard server's commands and client (dashboard/), the Robotiq 2F-85's URCap socket and Modbus
# RTU frames and its driver (robotiq/), the primary interface's state, messages and client
# (primary/), TCP with timeouts (net/), the URScript programs of each move (urscript/), the UR arm
# driver (ur/) and busboy's controller emulator (emulator/). Each part lists its sources in its
# own sources.cmake.
set(busboy_robot_io_sources byte_io.cpp net/tcp.cpp urscript/move_script.cpp net/client_loop.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/rtde/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/dashboard/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/robotiq/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/primary/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/ur/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/emulator/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/emulator/gripper_sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/emulator/protocol_sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/realsense/sources.cmake)
add_library(busboy_robot_io STATIC ${busboy_robot_io_sources})
add_library(busboy::robot_io ALIAS busboy_robot_io)
target_include_directories(busboy_robot_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_robot_io PUBLIC busboy::core Threads::Threads PRIVATE busboy_warnings)
if(realsense2_FOUND)
  target_link_libraries(busboy_robot_io PRIVATE realsense2::realsense2)
endif()
# libmodbus for the gripper on a serial line
include(${CMAKE_CURRENT_SOURCE_DIR}/robotiq/modbus.cmake)
