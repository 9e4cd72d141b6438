# busboy::console — the console's logic, Qt-free: what every panel shows of a run, the camera's
# overlay, the twin's orbit camera, the log's filter, the station a console runs on. The widgets
# (widgets/) are thin over it.
add_library(busboy_console STATIC
  camera_overlay.cpp
  cell_calibration.cpp
  device_report.cpp
  log_book.cpp
  orbit_view.cpp
  policy_preview.cpp
  run_presenter.cpp
  run_replay.cpp
)
add_library(busboy::console ALIAS busboy_console)
target_include_directories(busboy_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The replay reads the run log (runlog/: QtSql behind a Qt-free header).
target_link_libraries(busboy_console PUBLIC busboy::core busboy::runlog PRIVATE busboy_warnings)
