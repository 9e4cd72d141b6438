# libmodbus for the gripper on a serial line (robotiq_modbus_link.cpp; Debian libmodbus-dev).
# Included after add_library(busboy_robot_io); PRIVATE: the driver's header keeps modbus.h out.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus)
target_link_libraries(busboy_robot_io PRIVATE PkgConfig::MODBUS)
