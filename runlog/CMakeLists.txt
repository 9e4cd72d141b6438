# busboy::runlog — the run log: runs and their actions in SQLite through QtSql (no widgets).
add_library(busboy_runlog STATIC run_log.cpp)
add_library(busboy::runlog ALIAS busboy_runlog)
target_include_directories(busboy_runlog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_runlog PUBLIC busboy::core PRIVATE Qt5::Core Qt5::Sql busboy_warnings)
