busboy_add_gtest(core_model_tests test_rng.cpp test_footprint.cpp test_stack_geometry.cpp test_table_state.cpp test_scene_file.cpp test_tiers.cpp
                 test_cell_file.cpp test_contact_along.cpp)
