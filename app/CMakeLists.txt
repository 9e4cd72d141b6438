# The executables. Option parsing lives in small libraries so that tests can reach it.
find_package(CLI11 CONFIG REQUIRED)

# The build's version and git revision, which every tool prints on --version and busboy-eval
# records with every evaluation. The revision is written at build time, not configure time, so
# that it is the commit really built; the file changes only when the revision does.
set(busboy_revision_source ${CMAKE_CURRENT_BINARY_DIR}/build_revision.cpp)
add_custom_target(busboy_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${busboy_revision_source}
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/cli/build_revision.cpp.in
          -P ${PROJECT_SOURCE_DIR}/cmake/write_build_revision.cmake
  BYPRODUCTS ${busboy_revision_source}
  COMMENT "Reading the git revision")

# What every tool's options share: CLI11 reads the line, the project words what is wrong. CLI11 is
# only included by cli/command_line.cpp, so it stays a private dependency.
add_library(busboy_cli STATIC cli/build_info.cpp cli/cell_option.cpp cli/command_line.cpp cli/value_readers.cpp
            ${busboy_revision_source})
add_dependencies(busboy_cli busboy_revision)
target_include_directories(busboy_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_cli PUBLIC busboy::core PRIVATE CLI11::CLI11 busboy_warnings)
set_source_files_properties(cli/build_info.cpp PROPERTIES COMPILE_DEFINITIONS "BUSBOY_VERSION=\"${PROJECT_VERSION}\"")

add_library(busboy_eval_cli STATIC eval/eval_options.cpp)
target_link_libraries(busboy_eval_cli PUBLIC busboy_cli busboy::core PRIVATE busboy_warnings)

# What busboy-eval writes and reads besides its options: the tables and episodes, the scenes of
# a shard, merges of shards, and the run database (through the run log; no Qt here).
add_library(busboy_eval_app STATIC eval/episode_report.cpp eval/eval_report.cpp eval/eval_scenes.cpp
            eval/shard_merge.cpp eval/batch_log.cpp)
target_link_libraries(busboy_eval_app PUBLIC busboy_eval_cli busboy::core PRIVATE busboy::runlog busboy_warnings)

add_executable(busboy-eval eval/main.cpp)
target_link_libraries(busboy-eval PRIVATE busboy_eval_app busboy_eval_cli busboy::twin busboy::core busboy_warnings)

add_library(busboy_render_cli STATIC render/render_options.cpp)
target_link_libraries(busboy_render_cli PUBLIC busboy_cli busboy::core PRIVATE busboy_warnings)

add_executable(busboy-render render/main.cpp)
target_link_libraries(busboy-render PRIVATE busboy_render_cli busboy::twin busboy::core busboy_warnings)

add_library(busboy_detect_cli STATIC detect/detect_options.cpp)
target_link_libraries(busboy_detect_cli PUBLIC busboy_cli PRIVATE busboy_warnings)

add_executable(busboy-detect detect/main.cpp)
target_link_libraries(busboy-detect PRIVATE busboy_detect_cli busboy::console busboy::core opencv_core opencv_imgcodecs
                      opencv_imgproc busboy_warnings)

add_library(busboy_bench_cli STATIC perception_bench/bench_options.cpp)
target_link_libraries(busboy_bench_cli PUBLIC busboy_cli busboy::core PRIVATE busboy::twin busboy_warnings)

add_executable(busboy-perception-bench perception_bench/main.cpp)
target_link_libraries(busboy-perception-bench PRIVATE busboy_bench_cli busboy::twin busboy::core busboy_warnings)

# busboy-frames: recordings imported from other software, and listed.
add_library(busboy_frames_cli STATIC frames/frames_options.cpp)
target_link_libraries(busboy_frames_cli PUBLIC busboy_cli PRIVATE busboy_warnings)

add_executable(busboy-frames frames/main.cpp)
target_link_libraries(busboy-frames PRIVATE busboy_frames_cli busboy::core busboy_warnings)

# busboy-ursim, the UR controller emulator.
add_library(busboy_ursim_cli STATIC ursim/ursim_options.cpp)
target_link_libraries(busboy_ursim_cli PUBLIC busboy_cli busboy::robot_io PRIVATE busboy_warnings)

add_executable(busboy-ursim ursim/main.cpp)
target_link_libraries(busboy-ursim PRIVATE busboy_ursim_cli busboy::robot_io busboy_warnings)

# busboy, the operator console: the window (widgets/) on the simulated station.
add_library(busboy_console_app STATIC busboy/console_options.cpp busboy/simulated_station.cpp busboy/robot_station.cpp
            busboy/long_run_memory.cpp)
target_include_directories(busboy_console_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/busboy)
target_link_libraries(busboy_console_app PUBLIC busboy_cli busboy::console busboy::twin busboy::robot_io busboy::core Qt5::Core
                      PRIVATE busboy_warnings)

add_executable(busboy busboy/main.cpp)
target_link_libraries(busboy PRIVATE busboy_console_app busboy::widgets busboy_warnings)
