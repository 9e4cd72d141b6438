# The rtde sources (paths relative to robot_io/).
list(APPEND busboy_robot_io_sources
  rtde/rtde_package.cpp
  rtde/rtde_recipe.cpp
  rtde/rtde_data_package.cpp
  rtde/rtde_control.cpp
  rtde/rtde_setup.cpp
  rtde/rtde_text_message.cpp
  rtde/rtde_stream_reader.cpp
  rtde/rtde_client.cpp)
