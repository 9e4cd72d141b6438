# The robotiq sources (paths relative to robot_io/).
list(APPEND busboy_robot_io_sources robotiq/robotiq_status.cpp robotiq/robotiq_socket.cpp
     robotiq/robotiq_modbus.cpp robotiq/robotiq_calibration.cpp)
# The transports (socket, Modbus RTU) and the driver over them.
list(APPEND busboy_robot_io_sources robotiq/robotiq_socket_link.cpp robotiq/robotiq_modbus_link.cpp
     robotiq/robotiq_gripper.cpp)
