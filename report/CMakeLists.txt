# busboy::report — reports of the run history as self-contained HTML and as PDF (QtGui's
# QPainter, QTextDocument and QPdfWriter; no widgets): Table I over a selection, the charts, one
# run's timeline, events and failures' frames.
find_package(Qt5 5.15 REQUIRED COMPONENTS Gui)
add_library(busboy_report STATIC report_charts.cpp report_tables.cpp run_report.cpp)
add_library(busboy::report ALIAS busboy_report)
target_include_directories(busboy_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_report PUBLIC busboy::history busboy::runlog busboy::core Qt5::Gui PRIVATE busboy_warnings)
