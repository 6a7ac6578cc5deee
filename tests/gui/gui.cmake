# GUI tests (Qt Test). They need no GL, so they run offscreen here and under xvfb-run in CI alike.
# leme_gui_test(NAME sources...): one Qt Test binary labelled `gui`.
function(leme_gui_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE leme_gui Qt6::Test leme_warnings)
  target_compile_definitions(${name} PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  # One at a time: they drive a live simulation with wall-clock waits, and on a 2-core machine
  # another test running beside them changes what they measure.
  set_tests_properties(${name} PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                       TIMEOUT 180 RUN_SERIAL TRUE)
endfunction()

leme_gui_test(test_gui_workbench gui/test_gui_workbench.cpp gui/gui_test_support.h)
leme_gui_test(test_gui_stall gui/test_gui_stall.cpp gui/gui_test_support.h)
# The stall measurement means something only on an otherwise idle machine. No display: the
# offscreen platform would find GLX under Xvfb and open the first screen's 3D views.
set_tests_properties(test_gui_stall PROPERTIES RUN_SERIAL TRUE
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")
# The baseline's first screen with its 3D views: on xcb under its own Xvfb of 1920 x 1080 (the
# offscreen platform has no OpenGL), and its stall measurement with the views open.
find_program(LEME_XVFB_RUN_GUI xvfb-run REQUIRED)
add_executable(test_gui_first_screen gui/test_gui_first_screen.cpp gui/gui_test_support.h)
target_link_libraries(test_gui_first_screen PRIVATE leme_gui Qt6::Test leme_warnings)
target_compile_definitions(test_gui_first_screen PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME test_gui_first_screen
         COMMAND ${LEME_XVFB_RUN_GUI} -a -s "-screen 0 1920x1080x24"
                 $<TARGET_FILE:test_gui_first_screen>)
set_tests_properties(test_gui_first_screen PROPERTIES LABELS gui TIMEOUT 240 RUN_SERIAL TRUE
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
leme_gui_test(test_gui_translations gui/test_gui_translations.cpp)
target_compile_definitions(test_gui_translations PRIVATE
  LEME_LUPDATE="$<TARGET_FILE:Qt6::lupdate>")
leme_gui_test(test_gui_panels gui/test_gui_panels.cpp gui/gui_test_support.h)
# The 3D docks render through Qt 3D: a display is needed (CI runs ctest under xvfb-run).
set_tests_properties(test_gui_panels PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
leme_gui_test(test_gui_binding gui/test_gui_binding.cpp gui/gui_test_support.h)
leme_gui_test(test_gui_history gui/test_gui_history.cpp gui/gui_test_support.h)
leme_gui_test(test_gui_serial_obc gui/test_gui_serial_obc.cpp)
leme_gui_test(test_gui_steering gui/test_gui_steering.cpp gui/gui_test_support.h)
leme_gui_test(test_gui_scheduler gui/test_gui_scheduler.cpp gui/gui_test_support.h)
if(TARGET leme_python)
  leme_gui_test(test_gui_scripts gui/test_gui_scripts.cpp gui/gui_test_support.h)
endif()
# Bad input by hand (issue 21); the body mesh case needs the 3D view: a display, as for panels.
leme_gui_test(test_gui_bad_input gui/test_gui_bad_input.cpp gui/gui_test_support.h)
set_tests_properties(test_gui_bad_input PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
