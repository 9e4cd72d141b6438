busboy_add_gtest(core_kinematics_tests test_forward_kinematics.cpp test_inverse_kinematics.cpp test_reach.cpp test_moves.cpp test_urdf_robot.cpp
                 test_official_urdf.cpp)
