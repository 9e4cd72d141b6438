# The console's window, offscreen (QtTest): every test function is its own CTest test.
add_executable(console_window_tests test_console_window.cpp)
set_target_properties(console_window_tests PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_include_directories(console_window_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(console_window_tests PRIVATE busboy_console_app busboy::widgets Qt5::Test busboy_warnings)
target_compile_definitions(console_window_tests PRIVATE BUSBOY_CONSOLE_EXE="$<TARGET_FILE:busboy>")
add_dependencies(console_window_tests busboy)
foreach(test stepThreeActions approveWithOneSkip pauseMidActionThenResume abortIsLogged autoRunEqualsBusboyEval
        protectiveStopRaisesTheBannerUntilAcknowledged layoutSurvivesARestart cameraViewShowsTheFrameAndHoverNamesItems
        twinViewIsNotBlankAndFollowsTheArm executableWritesItsScreenshotAndMetrics)
  add_test(NAME ConsoleWindow.${test} COMMAND console_window_tests ${test})
  set_tests_properties(ConsoleWindow.${test} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=;XDG_RUNTIME_DIR=/tmp")
endforeach()

# busboy's command line, without a window.
busboy_add_gtest(console_options_tests test_console_options.cpp)
target_link_libraries(console_options_tests PRIVATE busboy_console_app)
