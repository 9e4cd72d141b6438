# The UR arm driver and the emulator's controller (file names relative to tests/robot_io/).
list(APPEND busboy_robot_io_tests test_urscript_program.cpp test_ur_arm.cpp test_ursim_clearing.cpp)
