# busboy::console — the console's logic, Qt-free: what every panel shows of a run. The widgets
# (issue 11's widgets/ library) are thin over it.
add_library(busboy_console STATIC policy_preview.cpp run_presenter.cpp)
add_library(busboy::console ALIAS busboy_console)
target_include_directories(busboy_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_console PUBLIC busboy::core PRIVATE busboy_warnings)
