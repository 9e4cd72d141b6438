# The History dock's logic against small literal databases: reading, filters, chart numbers,
# compare, CSV, deleting runs.
busboy_add_gtest(history_tests test_run_history.cpp test_history_filter.cpp test_history_charts.cpp
                 test_history_export.cpp)
target_link_libraries(history_tests PRIVATE busboy::history busboy::runlog Qt5::Core Qt5::Sql)
