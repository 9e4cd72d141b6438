busboy_add_gtest(app_eval_tests test_eval_options.cpp test_eval_merge.cpp)
target_link_libraries(app_eval_tests PRIVATE busboy_eval_cli busboy_eval_app)

# busboy-eval run end to end: its database against its JSON, its shards, merges of their files.
busboy_add_gtest(app_eval_run_tests test_eval_runs.cpp)
target_link_libraries(app_eval_run_tests PRIVATE busboy::runlog)
target_compile_definitions(app_eval_run_tests PRIVATE BUSBOY_EVAL="$<TARGET_FILE:busboy-eval>"
                           BUSBOY_VERSION="${PROJECT_VERSION}")
add_dependencies(app_eval_run_tests busboy-eval)

# The command-line glue the tools share, and the other tools' command lines.
busboy_add_gtest(app_cli_tests test_command_line.cpp test_value_readers.cpp test_detect_options.cpp
                 test_bench_options.cpp test_render_options.cpp test_build_info.cpp)
target_compile_definitions(app_cli_tests PRIVATE BUSBOY_VERSION="${PROJECT_VERSION}" BUSBOY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(app_cli_tests PRIVATE busboy_cli busboy_detect_cli busboy_bench_cli busboy_render_cli)

# busboy-ursim's and busboy-frames' command lines.
busboy_add_gtest(app_tools_tests test_ursim_options.cpp test_frames_options.cpp)
target_link_libraries(app_tools_tests PRIVATE busboy_ursim_cli busboy_frames_cli)

# The busboy-eval executable end to end: exit codes, messages, files written.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_cli.cmake)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(out ${CMAKE_CURRENT_BINARY_DIR})
function(busboy_cli_test name code regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:busboy-eval>;${ARGN}"
           -DEXPECT_CODE=${code} "-DEXPECT_OUTPUT=${regex}" -P ${expect})
endfunction()
busboy_cli_test(busboy_eval.help 0 "Usage: busboy-eval" --help)
busboy_cli_test(busboy_eval.unknown_tier 2 "unknown tier '7'" --tiers 7)
busboy_cli_test(busboy_eval.unknown_option 2 "unknown argument '--fast'" --fast)
busboy_cli_test(busboy_eval.missing_scene_file 1 "nowhere.json: cannot open" --scene ${data}/nowhere.json)
busboy_cli_test(busboy_eval.bad_scene_file 1 "items\\[1\\].kind: unknown kind \"plate\""
                --scene ${data}/unknown_kind.json)
busboy_cli_test(busboy_eval.scene_file 0 "two_cups_and_a_bowl \\| random"
                --scene ${data}/two_cups_and_a_bowl.json --scenes 3 --noise off --no-progress)
busboy_cli_test(busboy_eval.unwritable_json 1 "cannot open for writing"
                --tiers 1 --scenes 1 --json ${out}/no/such/dir/out.json --no-progress)
busboy_cli_test(busboy_eval.bad_bin_delay 2 "--bin-delay: expected seconds from 0 to 3600, got 'soon'"
                --bin-delay 0,soon)
busboy_cli_test(busboy_eval.bad_shard 2 "--shard: expected K/N with whole numbers 1 <= K <= N, got '3/2'"
                --shard 3/2)
busboy_cli_test(busboy_eval.merge_missing_file 1 "nowhere.json: cannot open" --merge ${data}/nowhere.json)
busboy_cli_test(busboy_eval.merge_not_an_evaluation 1 "unknown_kind.json: expected what busboy-eval --json writes"
                --merge ${data}/unknown_kind.json)
busboy_cli_test(busboy_eval.missing_urdf 1 "nowhere.urdf: cannot open the URDF"
                --tiers 1 --scenes 1 --urdf ${data}/nowhere.urdf --no-progress)
busboy_cli_test(busboy_eval.calibrate 0 "fitted sensing_s = [0-9.]+ s; largest error"
                --calibrate --scenes 10 --no-progress)
busboy_cli_test(busboy_eval.bin_delays 0 "bin delay 3.0 s each way"
                --tiers 0-bowls --scenes 3 --bin-delay 0,3 --no-progress --json ${out}/delays.json)
busboy_cli_test(busboy_eval.simple_time_model 0 "time model simple"
                --tiers 1 --scenes 3 --time-model simple --no-progress)
busboy_cli_test(busboy_eval.ur5e 0 "kinematic \\(busboy_cell_ur5e\\)"
                --tiers 1 --scenes 3 --arm ur5e --no-progress)
busboy_cli_test(busboy_eval.twin_devices 0 "actions executed on the twin's devices"
                --tiers 1 --scenes 2 --devices twin --noise off --no-progress)
busboy_cli_test(busboy_eval.table 0 "\\| 1 \\| random \\| 5 \\|.*\\| stack \\|"
                --tiers 0-cups,1,2 --scenes 5 --seed 1 --noise off --no-progress
                --json ${out}/eval.json --csv ${out}/eval.csv)
busboy_cli_test(busboy_eval.consolidate 0 "\\| consolidate \\|.*\\| 0.0% \\|"
                --tiers 1 --policies random,consolidate --scenes 3 --noise off --no-progress)
busboy_cli_test(busboy_eval.banquet 0 "\\| banquet \\| consolidate \\| 1 \\|"
                --tiers banquet --time-model simple --policies consolidate --scenes 1 --no-progress)
add_test(NAME busboy_eval.json_rows
         COMMAND ${CMAKE_COMMAND} -DFILE=${out}/eval.json -DROWS=9
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_eval_json.cmake)
add_test(NAME busboy_eval.delay_rows
         COMMAND ${CMAKE_COMMAND} -DFILE=${out}/delays.json -DROWS=6
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_eval_json.cmake)
set_tests_properties(busboy_eval.bin_delays PROPERTIES FIXTURES_SETUP delay_json)
set_tests_properties(busboy_eval.delay_rows PROPERTIES FIXTURES_REQUIRED delay_json)
set_tests_properties(busboy_eval.table PROPERTIES FIXTURES_SETUP eval_json)
set_tests_properties(busboy_eval.json_rows PROPERTIES FIXTURES_REQUIRED eval_json)

# busboy-render end to end, with no display: the frame folder, the overview PNG, bad options.
function(busboy_render_test name code regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:busboy-render>;${ARGN}" -DEXPECT_CODE=${code} "-DEXPECT_OUTPUT=${regex}"
           -P ${expect})
endfunction()
busboy_render_test(busboy_render.camera 0 "wrote .*color.png, depth.png, camera.json, scene.json"
                   --tier 2 --seed 3 --view camera --out ${out}/frame)
busboy_render_test(busboy_render.overview 0 "wrote .*overview.png" --tier 1 --seed 2 --view overview
                   --out ${out}/overview.png --size 640x360)
busboy_render_test(busboy_render.scene_file 0 "wrote" --scene ${data}/two_cups_and_a_bowl.json
                   --view camera --out ${out}/frame_file --noise off)
busboy_render_test(busboy_render.no_out 2 "--out is required" --tier 1)
busboy_render_test(busboy_render.bad_view 2 "--view: expected camera or overview, got 'side'" --view side --out x)
busboy_render_test(busboy_render.bad_joints 2 "--joints: expected six angles" --joints 1,2,3 --out x)
busboy_render_test(busboy_render.bad_scene 1 "items\\[1\\].kind: unknown kind" --scene ${data}/unknown_kind.json
                   --out ${out}/bad)
busboy_render_test(busboy_render.missing_urdf 1 "nowhere.urdf: cannot open" --urdf ${data}/nowhere.urdf --out ${out}/x)

# busboy-detect on the frame busboy-render wrote above.
function(busboy_detect_test name code regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:busboy-detect>;${ARGN}"
           -DEXPECT_CODE=${code} "-DEXPECT_OUTPUT=${regex}" -P ${expect})
endfunction()
busboy_detect_test(busboy_detect.frame 0 "\"format\": \"busboy-scene\".*\"kind\": \"bowl\".*\"on\": \"bowl-"
                   ${out}/frame --annotate ${out}/annotated.png)
busboy_detect_test(busboy_detect.json 0 ".*" ${out}/frame --json ${out}/detected.json)
busboy_detect_test(busboy_detect.missing 1 "nowhere/camera.json: cannot open" ${out}/nowhere)
busboy_detect_test(busboy_detect.no_frame 2 "a frame folder is required")
busboy_detect_test(busboy_detect.bad_option 2 "unknown argument '--fast'" ${out}/frame --fast)
set_tests_properties(busboy_render.camera PROPERTIES FIXTURES_SETUP rendered_frame)
set_tests_properties(busboy_detect.frame busboy_detect.json busboy_detect.bad_option PROPERTIES
                     FIXTURES_REQUIRED rendered_frame)
# The detected scene is a valid scene file: busboy-eval runs on it.
busboy_cli_test(busboy_detect.scene_runs 0 "detected \\| random" --scene ${out}/detected.json --scenes 2
                --no-progress)
set_tests_properties(busboy_detect.json PROPERTIES FIXTURES_SETUP detected_scene)
set_tests_properties(busboy_detect.scene_runs PROPERTIES FIXTURES_REQUIRED detected_scene)

# The closed loop and the perception benchmark render, so they run with no display as well.
function(busboy_gl_test name target code regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:${target}>;${ARGN}" -DEXPECT_CODE=${code} "-DEXPECT_OUTPUT=${regex}"
           -P ${expect})
endfunction()
busboy_gl_test(busboy_eval.perception busboy-eval 0 "decisions from the perceived state.*\\| stack \\| 2 \\|"
               --tiers 2 --scenes 2 --policies random,stack --devices twin --perception on --no-progress)
busboy_cli_test(busboy_eval.perception_needs_twin 2 "--perception on needs --devices twin" --perception on)
busboy_cli_test(busboy_eval.bad_perception 2 "--perception: expected on or off, got 'maybe'" --perception maybe)
busboy_gl_test(busboy_perception_bench.run busboy-perception-bench 0 "\\| 0-cups \\| 2 \\| 12 \\|.*\\| all \\| 4 \\|"
               --tiers 0-cups,2 --scenes 2 --no-progress --json ${out}/perception.json)
busboy_gl_test(busboy_perception_bench.help busboy-perception-bench 0 "Usage: busboy-perception-bench" --help)
busboy_gl_test(busboy_perception_bench.bad_scenes busboy-perception-bench 2
               "--scenes: expected a whole number of at least 1, got 'many'" --scenes many)
busboy_gl_test(busboy_perception_bench.bad_tier busboy-perception-bench 2 "--tiers: unknown tier '9'" --tiers 9)
busboy_gl_test(busboy_perception_bench.bad_option busboy-perception-bench 2 "unknown argument '--fast'" --fast)

# --cell FILE in every tool: a good file runs, a bad one is refused with its field and value.
busboy_cli_test(busboy_eval.cell_file 0 "\\| 1 \\| random \\| 2 \\|"
                --cell ${data}/ur5e_cell.json --tiers 1 --scenes 2 --noise off --no-progress)
busboy_cli_test(busboy_eval.bad_cell_file 1 "bad_cell.json: camera.intrinsics.fx: -3 must be positive"
                --cell ${data}/bad_cell.json --tiers 1 --scenes 1 --no-progress)
busboy_cli_test(busboy_eval.cell_and_arm 2 "--arm and --cell: the cell file names the arm"
                --cell ${data}/ur5e_cell.json --arm ur5)
busboy_render_test(busboy_render.cell_file 0 "wrote" --cell ${data}/ur5e_cell.json --tier 1 --view camera
                   --out ${out}/cell_frame --noise off)
busboy_render_test(busboy_render.blind_camera 1
                   "blind_camera_cell.json: camera.camera_to_table: .*the camera cannot see the table"
                   --cell ${data}/blind_camera_cell.json --out ${out}/blind)
busboy_detect_test(busboy_detect.bad_cell_file 1 "bad_cell.json: camera.intrinsics.fx: -3 must be positive"
                   ${out}/frame --cell ${data}/bad_cell.json)
set_tests_properties(busboy_detect.bad_cell_file PROPERTIES FIXTURES_REQUIRED rendered_frame)
add_test(NAME busboy_ursim.bad_cell_file COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:busboy-ursim>;--cell;${data}/bad_cell.json"
         -DEXPECT_CODE=1 "-DEXPECT_OUTPUT=bad_cell.json: camera.intrinsics.fx: -3 must be positive" -P ${expect})
add_test(NAME busboy_console.bad_cell_file
         COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ${CMAKE_COMMAND}
                 "-DCOMMAND=$<TARGET_FILE:busboy>;--offscreen;--cell;${data}/blind_camera_cell.json" -DEXPECT_CODE=2
                 "-DEXPECT_OUTPUT=blind_camera_cell.json: camera.camera_to_table: .*the camera cannot see the table"
                 -P ${expect})
busboy_take_slots()
