include(GoogleTest)

# CTest's slots: the default test preset runs three jobs over a resource of two "cores"
# (tests/ctest_slots.json). Every test takes one core, so at most two run at once, as on the
# machine's two cores; soak.short, which mostly waits on its kills and the emulator's fault
# timeouts, takes none and runs beside them as the third job. Without the preset's resource file
# CTest ignores the slots. The sanitizer presets run two jobs: there the soak is busy enough that
# a third job slowed the suite (861 s against 727 s under ASan).
set(busboy_slot RESOURCE_GROUPS cores:1)
# Gives every test that add_test() made in the calling directory its core, soak.short excepted.
function(busboy_take_slots)
  get_property(tests DIRECTORY PROPERTY TESTS)
  list(REMOVE_ITEM tests soak.short)
  if(tests)
    set_tests_properties(${tests} PROPERTIES ${busboy_slot})
  endif()
endfunction()

# One GoogleTest executable per area, discovered by CTest.
function(busboy_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE busboy::core GTest::gtest GTest::gmock GTest::gtest_main
                        busboy_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${busboy_slot})
endfunction()

add_subdirectory(core/calibration)
add_subdirectory(core/execution)
add_subdirectory(core/kinematics)
add_subdirectory(core/model)
add_subdirectory(core/perception)
add_subdirectory(core/planning)
add_subdirectory(core/recording)
add_subdirectory(core/run)
add_subdirectory(core/sim)
add_subdirectory(app)
add_subdirectory(twin)
add_subdirectory(robot_io)
add_subdirectory(runlog)
add_subdirectory(history)
add_subdirectory(report)
add_subdirectory(console)
add_subdirectory(widgets)
add_subdirectory(packaging)
add_subdirectory(soak)
if(BUSBOY_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
