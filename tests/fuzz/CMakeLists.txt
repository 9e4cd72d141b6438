# The libFuzzer targets, one per input busboy takes from outside (tests/fuzz/README.md). Built
# by the preset "fuzz" (clang, ASan, UBSan): `cmake --preset fuzz && cmake --build --preset fuzz`.
# Each links the library that really parses its input; tests/fuzz/run.sh runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BUSBOY_BUILD_FUZZERS needs clang (libFuzzer): use the preset \"fuzz\"")
endif()

add_custom_target(fuzzers)

# busboy_fuzzer(NAME LIBRARIES...): NAME.cpp linked with libFuzzer's main.
function(busboy_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} busboy_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE BUSBOY_FUZZ_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(fuzzers ${name})
endfunction()

busboy_fuzzer(fuzz_scene_file busboy::model)
busboy_fuzzer(fuzz_cell_file busboy::model)
busboy_fuzzer(fuzz_urdf busboy::kinematics)
busboy_fuzzer(fuzz_frame_folder busboy::perception)
busboy_fuzzer(fuzz_recording_index busboy::recording)
busboy_fuzzer(fuzz_rtde busboy::robot_io)
busboy_fuzzer(fuzz_primary busboy::robot_io)
busboy_fuzzer(fuzz_dashboard busboy::robot_io)
busboy_fuzzer(fuzz_robotiq_socket busboy::robot_io)
busboy_fuzzer(fuzz_robotiq_modbus busboy::robot_io)
busboy_fuzzer(fuzz_run_database busboy::runlog busboy::history Qt5::Core Qt5::Sql)

# Writes the seeds that come from busboy's own serialisers (protocol packages, a frame folder, a
# recording, a run database) into tests/fuzz/corpus/: `cmake --build build-fuzz --target
# fuzz_seeds && build-fuzz/tests/fuzz/fuzz_seeds tests/fuzz/corpus`.
add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE busboy::robot_io busboy::runlog busboy_warnings Qt5::Core Qt5::Sql)
target_include_directories(fuzz_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fuzz_seeds PRIVATE BUSBOY_FUZZ_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
set_target_properties(fuzz_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
