# Threaded code: the preset tsan runs these tests under ThreadSanitizer (ctest label "threads").
set_property(DIRECTORY PROPERTY LABELS threads)
# The console's window, offscreen (QtTest): every test function is its own CTest test.
add_executable(console_window_tests test_console_window.cpp)
set_target_properties(console_window_tests PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_include_directories(console_window_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(console_window_tests PRIVATE busboy_console_app busboy::widgets Qt5::Test busboy_warnings)
target_compile_definitions(console_window_tests PRIVATE BUSBOY_CONSOLE_EXE="$<TARGET_FILE:busboy>")
add_dependencies(console_window_tests busboy)
foreach(test stepThreeActions approveWithOneSkip pauseMidActionThenResume abortIsLogged autoRunEqualsBusboyEval
        protectiveStopRaisesTheBannerUntilAcknowledged layoutSurvivesARestart cameraViewShowsTheFrameAndHoverNamesItems
        twinViewIsNotBlankAndFollowsTheArm aRecordedRunPlaysBackToTheSameClearing executableWritesItsScreenshotAndMetrics
        aSceneWithAnItemOffTheTableIsRefusedAndTheTableStays logPanelKeepsTheNewestEntriesAndFilters)
  add_test(NAME ConsoleWindow.${test} COMMAND console_window_tests ${test})
  set_tests_properties(ConsoleWindow.${test} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=;XDG_RUNTIME_DIR=/tmp")
endforeach()

# The replay of a logged run, offscreen (QtTest): one CTest test per function.
add_executable(console_replay_tests test_console_replay.cpp)
set_target_properties(console_replay_tests PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_include_directories(console_replay_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(console_replay_tests PRIVATE busboy_console_app busboy::widgets Qt5::Test busboy_warnings)
target_compile_definitions(console_replay_tests PRIVATE BUSBOY_EVAL_EXE="$<TARGET_FILE:busboy-eval>")
add_dependencies(console_replay_tests busboy-eval)
foreach(test replayShowsTheStoredFramesAndTouchesNoDevice aLiveRunAndABatchEvaluationInOneHistory
        aReplayIsRefusedWhileARunGoesOn)
  add_test(NAME ConsoleReplay.${test} COMMAND console_replay_tests ${test})
  set_tests_properties(ConsoleReplay.${test} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=;XDG_RUNTIME_DIR=/tmp")
endforeach()

# busboy's command line, without a window.
busboy_add_gtest(console_options_tests test_console_options.cpp)
target_link_libraries(console_options_tests PRIVATE busboy_console_app)

# The console killed in the middle of a run, and the database it leaves.
busboy_add_gtest(console_crash_tests test_console_crash.cpp)
target_link_libraries(console_crash_tests PRIVATE busboy::runlog Qt5::Core Qt5::Sql)
target_compile_definitions(console_crash_tests PRIVATE BUSBOY_CONSOLE_EXE="$<TARGET_FILE:busboy>")
add_dependencies(console_crash_tests busboy)

# The History dock, offscreen (QtTest): table, filters, charts, compare, export, delete, replay,
# and the dock in the console's window. One CTest test per function.
add_executable(history_dock_tests test_history_dock.cpp)
set_target_properties(history_dock_tests PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_include_directories(history_dock_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(history_dock_tests PRIVATE busboy_console_app busboy::widgets Qt5::Test busboy_warnings)
foreach(test tableShowsTheRuns aFilterNarrowsTheTable chartsHaveTheirSeriesAndHoverNamesARun compareShowsBothRuns
        exportWritesTheFilteredRuns deleteAsksThenRemovesTheRun replayIsAskedForTheSelectedRun
        theConsoleShowsARunInItsHistoryDockOnceItEnded)
  add_test(NAME HistoryDock.${test} COMMAND history_dock_tests ${test})
  set_tests_properties(HistoryDock.${test} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=;XDG_RUNTIME_DIR=/tmp")
endforeach()

# The console on a UR controller (busboy's emulator on loopback), offscreen (QtTest): a whole
# clearing over the real protocols, a protective stop and a dropped connection.
add_executable(console_robot_tests test_console_robot.cpp)
set_target_properties(console_robot_tests PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_include_directories(console_robot_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(console_robot_tests PRIVATE busboy_console_app busboy::widgets busboy::runlog busboy::robot_io Qt5::Test
                      busboy_warnings)
foreach(test tier1ClearsThroughTheEmulatorAsInTheSimulatedCell aProtectiveStopPausesTheRunUntilAcknowledgeSendsTheUnlock
        aDroppedConnectionFaultsTheRunAndLosesNoLoggedAction)
  add_test(NAME ConsoleRobot.${test} COMMAND console_robot_tests ${test})
  set_tests_properties(ConsoleRobot.${test} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=;XDG_RUNTIME_DIR=/tmp")
endforeach()

# The Calibration dock, offscreen (QtTest): the simulated cell calibrated from its own frames,
# and a frame without the board refused. One CTest test per function.
add_executable(calibration_dock_tests test_calibration_dock.cpp)
set_target_properties(calibration_dock_tests PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_include_directories(calibration_dock_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(calibration_dock_tests PRIVATE busboy_console_app busboy::widgets Qt5::Test busboy_warnings)
foreach(test theSimulatedCellCalibratesFromItsOwnFrames theStepsWaitWhileARunGoesOn aFrameWithoutTheBoardIsRefusedWithTheReason)
  add_test(NAME CalibrationDock.${test} COMMAND calibration_dock_tests ${test})
  set_tests_properties(CalibrationDock.${test} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=;XDG_RUNTIME_DIR=/tmp")
endforeach()
busboy_take_slots()
