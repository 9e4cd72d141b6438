busboy_add_gtest(core_sim_tests test_outcome_simulator.cpp test_episode.cpp test_evaluation.cpp
                 test_calibration.cpp test_simulated_devices.cpp test_second_catalogue.cpp)
