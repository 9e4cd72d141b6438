busboy_add_gtest(core_planning_tests test_rules.cpp test_grasp_candidates.cpp test_policies.cpp test_actions.cpp
                 test_consolidate_policy.cpp test_clearing_optimum.cpp test_banquet_scene.cpp test_action_json.cpp
                 test_exact_optimum.cpp exhaustive_reference.cpp random_tables.cpp reference_comparison.cpp
                 test_trip_dominance.cpp test_bare_chains.cpp test_cost_bounds.cpp test_plan_validity.cpp
                 test_pull_chains.cpp test_stack_set_map.cpp test_part_grasps.cpp
                 test_far_stacks.cpp test_far_pulls.cpp test_pair_ends.cpp)

# The same checks on as many random tables as asked, printed: figures for the notes, and tables
# to make tests of (optimum_scan.cpp). Built with the tests, run by hand.
add_executable(optimum_scan optimum_scan.cpp exhaustive_reference.cpp random_tables.cpp
               reference_comparison.cpp)
target_link_libraries(optimum_scan PRIVATE busboy::core busboy_cli busboy_warnings)
set_target_properties(optimum_scan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
