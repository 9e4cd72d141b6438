# The controller emulator's arm, URScript and RTDE sources (paths relative to robot_io/).
list(APPEND busboy_robot_io_sources emulator/rtde_server.cpp emulator/urscript_program.cpp
     emulator/emulated_controller.cpp emulator/emulated_controller_views.cpp emulator/ursim.cpp)
