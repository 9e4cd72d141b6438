# The emulator's primary and dashboard servers (paths relative to robot_io/).
list(APPEND busboy_robot_io_sources emulator/dashboard_server.cpp emulator/primary_server.cpp)
