include(GoogleTest)

# One GoogleTest executable per area, discovered by CTest.
function(busboy_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE busboy::core GTest::gtest GTest::gmock GTest::gtest_main
                        busboy_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core/execution)
add_subdirectory(core/kinematics)
add_subdirectory(core/model)
add_subdirectory(core/perception)
add_subdirectory(core/planning)
add_subdirectory(core/run)
add_subdirectory(core/sim)
add_subdirectory(app)
add_subdirectory(twin)
if(BUSBOY_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
