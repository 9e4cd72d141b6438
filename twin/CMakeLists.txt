# busboy::twin — the OpenSceneGraph digital twin: the cell scene from the URDF and assimp meshes,
# headless rendering through EGL, the simulated D455.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osg osgViewer osgDB osgGA osgUtil)
find_package(assimp REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_library(busboy_twin STATIC
  action_animation.cpp
  camera_rig.cpp
  cell_scene.cpp
  dish_mesh.cpp
  charuco_texture.cpp
  d455_artifacts.cpp
  headless_gl.cpp
  mesh_library.cpp
  offscreen_renderer.cpp
  scene_overlays.cpp
  simulated_camera.cpp
  twin_camera.cpp
  twin_cells.cpp
  utensil_shapes.cpp
)
add_library(busboy::twin ALIAS busboy_twin)
target_include_directories(busboy_twin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(busboy_twin SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(busboy_twin
  PUBLIC busboy::core ${OPENSCENEGRAPH_LIBRARIES}
  PRIVATE busboy_warnings assimp::assimp OpenGL::EGL OpenGL::OpenGL opencv_core opencv_imgproc)
