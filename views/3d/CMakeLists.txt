# The Qt 3D views (issue 8): attitude and orbit scenes as self-contained widgets fed by plain
# setters, so the workbench docks them without the views depending on the main window.
# Assimp reads the body meshes; Qt Concurrent reads them off the GUI thread.
find_package(assimp REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Concurrent)

add_library(leme_views3d STATIC
  albedo_layer_entity.cpp
  image_texture.cpp
  arrow_entity.cpp
  attitude_view.cpp
  camera_controller.cpp
  earth_sphere_geometry.cpp
  forward_effect.cpp
  frame_surface.cpp
  mesh_loader.cpp
  opengl_renderer.cpp
  orbit_tube_geometry.cpp
  orbit_view.cpp
  panel_editor.cpp
  scene_3d_widget.cpp
  scene_render_thread.cpp
  solar_panel_entity.cpp
  sun_sensor_entity.cpp
  triangle_mesh.cpp
  unlit_material.cpp
  vertex_mesh.cpp
)
# "views/3d/attitude_view.h" from the repository root.
target_include_directories(leme_views3d PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(leme_views3d
  PUBLIC Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::Widgets Qt6::Concurrent
  PRIVATE assimp::assimp leme_warnings)
# Same as leme_views: the kernel has EventManager::emit(), so Qt's keywords stay off.
target_compile_definitions(leme_views3d PUBLIC QT_NO_KEYWORDS)
