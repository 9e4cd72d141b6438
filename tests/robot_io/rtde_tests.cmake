# RTDE package tests (file names relative to tests/robot_io/).
list(APPEND busboy_robot_io_tests
  test_rtde_control.cpp
  test_rtde_setup.cpp
  test_rtde_text_message.cpp
  test_rtde_data_package.cpp
  test_rtde_stream_reader.cpp)
