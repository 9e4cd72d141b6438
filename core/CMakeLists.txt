# busboy::core — the Qt-free, OSG-free core, one static library per layer.
#
# Each layer sees only its own headers and those of the layers it links: its include path is a
# folder of the build tree holding one link, named after the layer, to its sources. A header of a
# layer it does not link is not on its path at all, so an include against the direction of
# dependencies fails to compile instead of slipping in.
#
#   common <- model <- scenario, kinematics, planning, perception, devices
#   kinematics, planning, devices <- execution <- run (+ perception) <- sim (+ scenario)
set(busboy_layer_root ${CMAKE_CURRENT_BINARY_DIR}/layers)

# busboy_layer(NAME SOURCES ... [PUBLIC deps...] [PRIVATE deps...])
function(busboy_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC;PRIVATE")
  set(target busboy_${name})
  add_library(${target} STATIC ${arg_SOURCES})
  add_library(busboy::${name} ALIAS ${target})
  set(include_root ${busboy_layer_root}/${name})
  file(MAKE_DIRECTORY ${include_root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${name} ${include_root}/${name} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${include_root})
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC} PRIVATE busboy_warnings ${arg_PRIVATE})
endfunction()

busboy_layer(common
  SOURCES common/atomic_file.cpp common/check.cpp common/format.cpp common/log.cpp common/rng.cpp
  PRIVATE Threads::Threads)

busboy_layer(model
  SOURCES model/camera_frame.cpp model/cell_file.cpp model/cell_file_checks.cpp model/cell_parameters.cpp model/footprint.cpp model/scene_file.cpp
          model/scene_validation.cpp model/stack_geometry.cpp model/table_state.cpp model/tableware.cpp
          model/vec.cpp
  PUBLIC busboy::common nlohmann_json::nlohmann_json Eigen3::Eigen)

busboy_layer(scenario
  SOURCES scenario/banquet.cpp scenario/tiers.cpp
  PUBLIC busboy::model)

busboy_layer(kinematics
  SOURCES kinematics/cell_robot.cpp kinematics/dh_from_chain.cpp kinematics/inverse_kinematics.cpp kinematics/moves.cpp kinematics/robot_model.cpp
          kinematics/ur_closed_form.cpp
          kinematics/trapezoid.cpp kinematics/ur_parameters.cpp kinematics/urdf_robot.cpp
  PUBLIC busboy::model
  PRIVATE urdfdom::urdfdom_model Threads::Threads)
# Where the URDF and meshes are found when BUSBOY_RESOURCES is not set.
set_source_files_properties(kinematics/urdf_robot.cpp PROPERTIES
  COMPILE_DEFINITIONS "BUSBOY_SOURCE_RESOURCES=\"${PROJECT_SOURCE_DIR}/resources\"")

busboy_layer(planning
  SOURCES planning/action.cpp planning/action_cost.cpp planning/action_json.cpp planning/clearing_planner.cpp
          planning/consolidate_policy.cpp planning/grasp_candidates.cpp planning/nominal_outcome.cpp
          planning/planning_model.cpp planning/policies.cpp planning/rules.cpp planning/rules_check.cpp
          planning/trip_candidates.cpp planning/built_trips.cpp planning/chained_trips.cpp
          planning/part_trips.cpp
          planning/interleaved_trips.cpp
          planning/trip_dominance.cpp
  PUBLIC busboy::model)

busboy_layer(perception
  SOURCES perception/circle_fit.cpp perception/detection_score.cpp perception/dish_finder.cpp
          perception/detection_file.cpp perception/height_map.cpp perception/item_detector.cpp perception/metal_pixels.cpp perception/rgbd_frame.cpp
          perception/tracker.cpp perception/utensil_finder.cpp perception/utensil_pixels.cpp
          perception/utensil_shape.cpp
  PUBLIC busboy::model
  PRIVATE opencv_core opencv_imgcodecs opencv_imgproc)

busboy_layer(devices
  SOURCES devices/devices.cpp
  PUBLIC busboy::model)

# Recordings of a camera's frames and the cameras that write and play them.
busboy_layer(recording
  SOURCES recording/recording.cpp recording/recorded_camera.cpp recording/frame_import.cpp
  PUBLIC busboy::devices busboy::perception
  PRIVATE opencv_core opencv_imgcodecs opencv_imgproc)

busboy_layer(execution
  SOURCES execution/action_executor.cpp execution/cell_motion.cpp execution/move_memo.cpp execution/execution_control.cpp
  PUBLIC busboy::devices busboy::kinematics busboy::planning)

busboy_layer(run
  SOURCES run/clearing_run.cpp run/clearing_run_controls.cpp run/run_metrics.cpp run/run_state.cpp run/table_perceiver.cpp
  PUBLIC busboy::execution busboy::perception)

busboy_layer(sim
  SOURCES sim/calibration.cpp sim/episode.cpp sim/evaluation.cpp sim/kinematic_time_model.cpp
          sim/outcome_simulator.cpp sim/paper_table.cpp sim/report.cpp sim/simulated_cell.cpp
          sim/simulated_devices.cpp sim/time_model.cpp sim/time_model_cost.cpp
  PUBLIC busboy::run busboy::scenario
  PRIVATE Threads::Threads)

# The cell's calibration: the camera from a ChArUco board on the table, the robot from touched points.
busboy_layer(calibration
  SOURCES calibration/camera_calibration.cpp calibration/charuco_board.cpp calibration/robot_table_fit.cpp
  PUBLIC busboy::model busboy::kinematics
  PRIVATE opencv_core opencv_imgproc opencv_aruco opencv_calib3d)

# Everything above the core links the whole of it.
add_library(busboy_core INTERFACE)
add_library(busboy::core ALIAS busboy_core)
target_link_libraries(busboy_core INTERFACE busboy::sim busboy::recording busboy::calibration)
