# The run log: runs and actions written and read back, interrupted runs, schema versions, errors.
busboy_add_gtest(runlog_tests test_run_log.cpp test_run_database.cpp test_run_recorder.cpp)
target_link_libraries(runlog_tests PRIVATE busboy::runlog Qt5::Core Qt5::Sql)
