busboy_add_gtest(core_planning_tests test_rules.cpp test_grasp_candidates.cpp test_policies.cpp test_actions.cpp
                 test_consolidate_policy.cpp test_clearing_optimum.cpp test_banquet_scene.cpp test_action_json.cpp
                 test_exact_optimum.cpp exhaustive_reference.cpp test_trip_dominance.cpp
                 test_bare_chains.cpp test_cost_bounds.cpp)
