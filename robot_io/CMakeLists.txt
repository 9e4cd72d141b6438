# busboy::robot_io — the real devices' protocols, Qt-free: RTDE packages (rtde/), the dashboard
# server's commands and replies (dashboard/), the Robotiq 2F-85's URCap socket and Modbus RTU
# frames (robotiq/), the primary interface's state and messages (primary/), TCP with timeouts
# (net/), the URScript programs of each move (urscript/), the RTDE client (rtde/) and the
# emulator's RTDE server (emulator/). The protocol parts list their sources in their own
# sources.cmake.
set(busboy_robot_io_sources byte_io.cpp emulator/rtde_server.cpp net/tcp.cpp primary/primary_packages.cpp
    urscript/move_script.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/rtde/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/dashboard/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/robotiq/sources.cmake)
add_library(busboy_robot_io STATIC ${busboy_robot_io_sources})
add_library(busboy::robot_io ALIAS busboy_robot_io)
target_include_directories(busboy_robot_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_robot_io PUBLIC busboy::core Threads::Threads PRIVATE busboy_warnings)
