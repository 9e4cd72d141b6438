# busboy::runlog — the run log: runs, their actions, frames and events in SQLite through QtSql
# (no widgets), with the schema's migrations and the writers' session locks.
add_library(busboy_runlog STATIC attached_run_database.cpp frame_store.cpp run_database.cpp run_log.cpp run_recorder.cpp session_lock.cpp)
add_library(busboy::runlog ALIAS busboy_runlog)
target_include_directories(busboy_runlog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_runlog PUBLIC busboy::core PRIVATE Qt5::Core Qt5::Sql Threads::Threads busboy_warnings)
