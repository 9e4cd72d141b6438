# busboy::history — the History dock's logic without widgets: the runs of a run database read in
# two queries, filtered in memory, the charts' numbers, compare, CSV export and deleting runs.
add_library(busboy_history STATIC
  history_browser.cpp
  history_charts.cpp
  history_columns.cpp
  history_csv.cpp
  history_filter.cpp
  run_comparison.cpp
  run_history.cpp
  run_summary.cpp
)
add_library(busboy::history ALIAS busboy_history)
target_include_directories(busboy_history PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_history PUBLIC busboy::runlog busboy::core Qt5::Core Qt5::Sql PRIVATE busboy_warnings)
