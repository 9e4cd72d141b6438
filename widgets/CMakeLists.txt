# busboy::widgets — the console's Qt widgets, each thin over console/ (what to show) and
# run/ (the engine). The Twin view draws through the twin's headless renderer; the History dock
# is thin over history/.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)

add_library(busboy_widgets STATIC
  calibration_dock.cpp
  camera_view.cpp
  frame_image.cpp
  history_chart_views.cpp
  history_compare.cpp
  history_filter_bar.cpp
  history_panel.cpp
  history_report.cpp
  history_table_model.cpp
  log_panel.cpp
  main_window.cpp
  main_window_replay.cpp
  main_window_run.cpp
  plan_panel.cpp
  preview_panel.cpp
  replay_bar.cpp
  replay_controller.cpp
  run_engine.cpp
  run_panel.cpp
  status_widgets.cpp
  twin_renderer.cpp
  twin_view.cpp
)
add_library(busboy::widgets ALIAS busboy_widgets)
set_target_properties(busboy_widgets PROPERTIES AUTOMOC ON)
target_include_directories(busboy_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_widgets
  PUBLIC busboy::console busboy::runlog busboy::twin busboy::core Qt5::Widgets Qt5::Concurrent
  PRIVATE busboy_warnings)
# The History dock: its logic in history/, its charts in QtCharts.
target_link_libraries(busboy_widgets PUBLIC busboy::history Qt5::Charts)
# Reports of the history (HTML and PDF).
target_link_libraries(busboy_widgets PRIVATE busboy::report)
