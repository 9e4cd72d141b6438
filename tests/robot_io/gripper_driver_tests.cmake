# gripper_driver_tests (file names relative to tests/robot_io/).
list(APPEND busboy_robot_io_tests test_emulated_gripper.cpp test_robotiq_gripper.cpp
     test_robotiq_gripper_modbus.cpp)
