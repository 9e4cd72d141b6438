# The console's logic, without a widget: what each run state shows.
busboy_add_gtest(console_tests test_run_presenter.cpp test_policy_preview.cpp)
target_link_libraries(console_tests PRIVATE busboy::console)
