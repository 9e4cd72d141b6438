# busboy::core — the Qt-free, OSG-free planning core.
add_library(busboy_core STATIC
  common/check.cpp
  common/format.cpp
  common/log.cpp
  common/rng.cpp
  model/cell_parameters.cpp
  model/footprint.cpp
  model/scene_file.cpp
  model/scene_validation.cpp
  model/stack_geometry.cpp
  model/table_state.cpp
  model/tableware.cpp
  model/vec.cpp
  planning/action.cpp
  planning/grasp_candidates.cpp
  planning/nominal_outcome.cpp
  planning/planning_model.cpp
  planning/policies.cpp
  planning/rules.cpp
  planning/rules_check.cpp
  scenario/tiers.cpp
  sim/episode.cpp
  sim/evaluation.cpp
  sim/outcome_simulator.cpp
  sim/report.cpp
  sim/time_model.cpp
)
add_library(busboy::core ALIAS busboy_core)
target_include_directories(busboy_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(busboy_core
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE busboy_warnings Threads::Threads)
