# Reports of the run history as HTML and PDF, with no display (a GUI application offscreen).
add_executable(report_tests test_run_report.cpp)
target_link_libraries(report_tests PRIVATE busboy::report GTest::gtest GTest::gmock Qt5::Gui busboy_warnings)
set_target_properties(report_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(report_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp" ${busboy_slot})
