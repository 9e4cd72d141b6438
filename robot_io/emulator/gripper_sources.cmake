# The emulator's gripper (paths relative to robot_io/).
list(APPEND busboy_robot_io_sources emulator/emulated_gripper.cpp emulator/gripper_socket_server.cpp
     emulator/gripper_modbus_pty.cpp)
