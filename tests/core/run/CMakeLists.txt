# Threaded code: the preset tsan runs these tests under ThreadSanitizer (ctest label "threads").
set_property(DIRECTORY PROPERTY LABELS threads)
# The clearing run: its state machine, modes and controls, faults, on the simulated cell.
busboy_add_gtest(core_run_tests test_run_state.cpp test_clearing_run.cpp test_run_faults.cpp)
