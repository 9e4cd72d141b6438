# Google Benchmark programs: figures, not pass/fail tests. They land in build/bin.
find_package(benchmark REQUIRED)
add_executable(bench_episodes bench_episodes.cpp)
target_link_libraries(bench_episodes PRIVATE busboy::core benchmark::benchmark busboy_warnings)
add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE busboy::core benchmark::benchmark busboy_warnings)
add_executable(bench_consolidate bench_consolidate.cpp)
target_link_libraries(bench_consolidate PRIVATE busboy::core benchmark::benchmark busboy_warnings)
add_executable(bench_preview bench_preview.cpp)
target_link_libraries(bench_preview PRIVATE busboy::console benchmark::benchmark busboy_warnings)
# The console's GUI thread under an Auto run (offscreen): a 10 ms timer's lateness.
add_executable(bench_gui_latency bench_gui_latency.cpp)
target_link_libraries(bench_gui_latency PRIVATE busboy_console_app busboy::widgets benchmark::benchmark busboy_warnings)
# The History dock on 10,000 runs (offscreen): open with its charts, and a filter's redraw.
add_executable(bench_history bench_history.cpp)
target_link_libraries(bench_history PRIVATE busboy::widgets busboy::history benchmark::benchmark busboy_warnings)
# RTDE: one typical output data package parsed against its recipe (target: at most 1 us).
add_executable(bench_rtde bench_rtde.cpp)
target_link_libraries(bench_rtde PRIVATE busboy::robot_io benchmark::benchmark busboy_warnings)
# The UR driver against the emulator in real time: command-to-motion latency, the 500 Hz stream.
add_executable(bench_ursim bench_ursim.cpp)
target_link_libraries(bench_ursim PRIVATE busboy::robot_io benchmark::benchmark busboy_warnings)
