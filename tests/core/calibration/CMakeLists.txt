# The cell's calibration: the robot-table fit, the ChArUco board and the camera's pose from it.
busboy_add_gtest(core_calibration_tests test_robot_table_fit.cpp test_camera_calibration.cpp)
# The synthetic camera images are warped with OpenCV.
target_link_libraries(core_calibration_tests PRIVATE opencv_core opencv_imgproc)
