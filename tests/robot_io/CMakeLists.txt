# Threaded code: the preset tsan runs these tests under ThreadSanitizer (ctest label "threads").
set_property(DIRECTORY PROPERTY LABELS threads)
# The real devices' protocols against literal bytes, the clients against the emulator on
# loopback. Each part lists its tests in its own file.
set(busboy_robot_io_tests test_byte_io.cpp test_tcp.cpp test_move_script.cpp test_primary_packages.cpp
    test_rtde_client.cpp test_realsense_frames.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/rtde_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gripper_dashboard_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gripper_driver_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/protocol_client_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/arm_tests.cmake)
if(busboy_robot_io_tests)
  busboy_add_gtest(robot_io_tests ${busboy_robot_io_tests})
  target_link_libraries(robot_io_tests PRIVATE busboy::robot_io)
endif()
