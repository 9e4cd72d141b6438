cmake_minimum_required(VERSION 3.25)
project(busboy VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Operator console and digital twin for a table-clearing robot cell")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# Every executable lands in build/bin so the README's commands are the same for all tools.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(BUSBOY_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BUSBOY_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(BUSBOY_WERROR "Treat compiler warnings as errors" OFF)
# The libFuzzer targets (tests/fuzz/) need clang: the preset "fuzz" builds them.
option(BUSBOY_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)

# mold links the ~60 programs (most of them test programs linking Qt, OpenSceneGraph and OpenCV)
# several times faster than GNU ld; it is a Debian package (packaging/debian-packages.txt).
find_program(BUSBOY_MOLD mold)
option(BUSBOY_USE_MOLD "Link with mold when it is installed" ON)
if(BUSBOY_USE_MOLD AND BUSBOY_MOLD)
  add_link_options(-fuse-ld=mold)
endif()
# A program records only the shared libraries it calls. busboy's layers are static libraries
# that declare their dependencies for every program linking them, so without this a test of
# the model layer loaded all of OpenCV, Qt and OpenSceneGraph (147 libraries, GDAL and GDCM
# with their start-up work among them): 0.24 s to start under AddressSanitizer against 0.05 s,
# for each of the suite's thousand test processes.
add_link_options(LINKER:--as-needed)

# Warnings are set here, once, and every target links this interface target.
add_library(busboy_warnings INTERFACE)
target_compile_options(busboy_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
if(BUSBOY_WERROR)
  target_compile_options(busboy_warnings INTERFACE -Werror)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs imgproc)
find_package(Threads REQUIRED)
# The run log (runlog/) stores runs in SQLite through QtSql; the console (widgets/, app/busboy)
# is Qt Widgets, its tests QtTest.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Sql Widgets Concurrent Test Charts)

add_subdirectory(core)
add_subdirectory(twin)
add_subdirectory(robot_io)
add_subdirectory(runlog)
add_subdirectory(history)
add_subdirectory(report)
add_subdirectory(console)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(packaging)

if(BUSBOY_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(BUSBOY_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
