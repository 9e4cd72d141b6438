# The dashboard sources (paths relative to robot_io/).
list(APPEND busboy_robot_io_sources dashboard/dashboard_modes.cpp dashboard/dashboard_protocol.cpp
     dashboard/dashboard_client.cpp)
