# The console's soak (issue 15): hundreds of runs back to back in one offscreen console on the
# simulated cell and through busboy-ursim with faults injected, and the console killed at random
# moments. CTest runs a short soak; the full one is `build/tests/console_soak --console build/bin/busboy`.
add_executable(console_soak soak_main.cpp soak_console.cpp soak_runs.cpp soak_kills.cpp)
set_target_properties(console_soak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_link_libraries(console_soak PRIVATE busboy_console_app busboy::widgets busboy::runlog busboy_cli Qt5::Sql busboy_warnings)
add_dependencies(console_soak busboy)
add_test(NAME soak.short
         COMMAND console_soak --sim-runs 12 --ursim-runs 10 --fault-every 2 --kills 4 --progress 0
                 --console $<TARGET_FILE:busboy>)
# It takes none of CTest's two slots (tests/CMakeLists.txt): the default test preset runs it as its third job.
set_tests_properties(soak.short PROPERTIES TIMEOUT 900 COST 1000 ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=;XDG_RUNTIME_DIR=/tmp")
