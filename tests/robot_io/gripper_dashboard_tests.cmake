# Robotiq and dashboard tests (file names relative to tests/robot_io/).
list(APPEND busboy_robot_io_tests test_dashboard_protocol.cpp test_robotiq_socket.cpp test_robotiq_modbus.cpp
     test_robotiq_calibration.cpp)
