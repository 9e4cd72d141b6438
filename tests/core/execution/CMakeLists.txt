# Threaded code: the preset tsan runs these tests under ThreadSanitizer (ctest label "threads").
set_property(DIRECTORY PROPERTY LABELS threads)
busboy_add_gtest(execution_tests test_action_executor.cpp test_action_animation.cpp test_cell_motion.cpp
                 test_move_memo.cpp)
target_link_libraries(execution_tests PRIVATE busboy::twin)
