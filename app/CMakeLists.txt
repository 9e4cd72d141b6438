# The executables. Option parsing lives in small libraries so that tests can reach it.
add_library(busboy_eval_cli STATIC eval/eval_options.cpp)
target_include_directories(busboy_eval_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_eval_cli PUBLIC busboy::core PRIVATE busboy_warnings)

add_executable(busboy-eval eval/main.cpp)
target_link_libraries(busboy-eval PRIVATE busboy_eval_cli busboy::twin busboy::core busboy_warnings)
target_compile_definitions(busboy-eval PRIVATE BUSBOY_VERSION="${PROJECT_VERSION}")

add_library(busboy_render_cli STATIC render/render_options.cpp)
target_include_directories(busboy_render_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_render_cli PUBLIC busboy::core PRIVATE busboy_warnings)

add_executable(busboy-render render/main.cpp)
target_link_libraries(busboy-render PRIVATE busboy_render_cli busboy::twin busboy::core busboy_warnings)

add_executable(busboy-detect detect/main.cpp)
target_link_libraries(busboy-detect PRIVATE busboy::core opencv_core opencv_imgcodecs opencv_imgproc busboy_warnings)

add_executable(busboy-perception-bench perception_bench/main.cpp)
target_link_libraries(busboy-perception-bench PRIVATE busboy::twin busboy::core busboy_warnings)
target_include_directories(busboy-perception-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
