# The UR arm driver's sources (paths relative to robot_io/).
list(APPEND busboy_robot_io_sources ur/ur_arm.cpp ur/ur_calibration.cpp ur/ur_connection.cpp)
