# Threaded code: the preset tsan runs these tests under ThreadSanitizer (ctest label "threads").
set_property(DIRECTORY PROPERTY LABELS threads)
busboy_add_gtest(core_sim_tests test_outcome_simulator.cpp test_episode.cpp test_evaluation.cpp
                 test_calibration.cpp test_simulated_devices.cpp test_second_catalogue.cpp)
