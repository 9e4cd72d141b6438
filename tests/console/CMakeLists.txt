# Threaded code: the preset tsan runs these tests under ThreadSanitizer (ctest label "threads").
set_property(DIRECTORY PROPERTY LABELS threads)
# The console's logic, without a widget: what each run state shows, the camera's overlay, the
# twin's orbit camera, the log's filter, the status bar's device report.
busboy_add_gtest(console_tests test_run_presenter.cpp test_policy_preview.cpp test_camera_overlay.cpp
                 test_console_parts.cpp test_run_replay.cpp test_cell_calibration.cpp)
target_link_libraries(console_tests PRIVATE busboy::console)
