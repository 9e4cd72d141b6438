# The clearing run: its state machine, modes and controls, faults, on the simulated cell.
busboy_add_gtest(core_run_tests test_run_state.cpp test_clearing_run.cpp test_run_faults.cpp)
