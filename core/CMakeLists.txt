# busboy::core — the Qt-free, OSG-free planning core.
add_library(busboy_core STATIC
  common/check.cpp
  common/format.cpp
  common/log.cpp
  common/rng.cpp
  devices/devices.cpp
  execution/action_executor.cpp
  kinematics/cell_motion.cpp
  kinematics/inverse_kinematics.cpp
  kinematics/moves.cpp
  kinematics/robot_model.cpp
  kinematics/trapezoid.cpp
  kinematics/ur_parameters.cpp
  kinematics/urdf_robot.cpp
  model/cell_parameters.cpp
  model/footprint.cpp
  model/scene_file.cpp
  model/scene_validation.cpp
  model/stack_geometry.cpp
  model/table_state.cpp
  model/tableware.cpp
  model/vec.cpp
  perception/circle_fit.cpp
  perception/detection_score.cpp
  perception/dish_finder.cpp
  perception/height_map.cpp
  perception/item_detector.cpp
  perception/rgbd_frame.cpp
  perception/tracker.cpp
  perception/utensil_finder.cpp
  perception/utensil_pixels.cpp
  perception/utensil_shape.cpp
  planning/action.cpp
  planning/action_cost.cpp
  planning/clearing_planner.cpp
  planning/consolidate_policy.cpp
  planning/grasp_candidates.cpp
  planning/nominal_outcome.cpp
  planning/planning_model.cpp
  planning/policies.cpp
  planning/rules.cpp
  planning/rules_check.cpp
  planning/trip_candidates.cpp
  scenario/banquet.cpp
  scenario/tiers.cpp
  sim/calibration.cpp
  sim/episode.cpp
  sim/device_runner.cpp
  sim/evaluation.cpp
  sim/kinematic_time_model.cpp
  sim/outcome_simulator.cpp
  sim/paper_table.cpp
  sim/report.cpp
  sim/time_model.cpp
  sim/time_model_cost.cpp
)
add_library(busboy::core ALIAS busboy_core)
target_include_directories(busboy_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_core
  PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE busboy_warnings Threads::Threads urdfdom::urdfdom_model opencv_core opencv_imgcodecs
          opencv_imgproc)
# Where the URDF and meshes are found when BUSBOY_RESOURCES is not set.
set_source_files_properties(kinematics/urdf_robot.cpp PROPERTIES
  COMPILE_DEFINITIONS "BUSBOY_SOURCE_RESOURCES=\"${PROJECT_SOURCE_DIR}/resources\"")
