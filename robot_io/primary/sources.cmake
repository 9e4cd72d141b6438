# The primary interface's sources (paths relative to robot_io/).
list(APPEND busboy_robot_io_sources primary/primary_packages.cpp primary/primary_client.cpp)
