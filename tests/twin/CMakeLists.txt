# The digital twin: headless rendering, the simulated D455, the cell scene and frame files.
# Rendering uses EGL on Mesa's surfaceless platform, so no X server or DISPLAY is needed.
busboy_add_gtest(twin_tests test_headless_render.cpp test_simulated_camera.cpp test_cell_scene.cpp
                 test_frame_files.cpp test_twin_camera.cpp test_height_map.cpp
                 test_item_detector.cpp test_perceiving_cell.cpp
                 test_mesh_orientation.cpp test_d455_artifacts.cpp test_charuco_calibration.cpp
                 test_second_catalogue.cpp)
target_link_libraries(twin_tests PRIVATE busboy::twin)
