# 3D view tests (issue 8; Qt Test). They render through Qt 3D with Mesa under Xvfb, so CTest starts
# them with xvfb-run; without a usable OpenGL they fail, never skip. Frames go to
# $LEME_VIEW_SCREENSHOTS (default: the temporary directory) as view-*.png.
# Sources are named from this file's directory, so the repository's tests/CMakeLists.txt and
# views/3d/standalone can both include it.
set(LEME_VIEWS3D_TEST_DIR ${CMAKE_CURRENT_LIST_DIR})
find_program(LEME_XVFB_RUN xvfb-run REQUIRED)

foreach(view IN ITEMS attitude_view orbit_view)
  add_executable(test_${view}
    ${LEME_VIEWS3D_TEST_DIR}/test_${view}.cpp
    ${LEME_VIEWS3D_TEST_DIR}/view_test_support.cpp)
  target_link_libraries(test_${view} PRIVATE leme_views3d Qt6::Test leme_warnings)
  target_compile_definitions(test_${view} PRIVATE
    LEME_RESOURCE_DIR="${LEME_VIEWS3D_TEST_DIR}/../../resources")
  add_test(NAME views3d.${view}
           COMMAND ${LEME_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_${view}>)
  set_tests_properties(views3d.${view} PROPERTIES
    LABELS gui TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
endforeach()

# The mesh loader needs no GL: it reads the meshes shipped in resources/ with Assimp.
add_executable(test_mesh_loader ${LEME_VIEWS3D_TEST_DIR}/test_mesh_loader.cpp)
target_link_libraries(test_mesh_loader PRIVATE leme_views3d Qt6::Test leme_warnings)
target_compile_definitions(test_mesh_loader PRIVATE
  LEME_RESOURCE_DIR="${LEME_VIEWS3D_TEST_DIR}/../../resources")
add_test(NAME views3d.mesh_loader COMMAND test_mesh_loader)
set_tests_properties(views3d.mesh_loader PROPERTIES TIMEOUT 60)
