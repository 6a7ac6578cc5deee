# The leme workbench (issue 6). leme_gui_core: what every feature uses (the simulation worker
# thread, the one steering path, layouts, the field history, the feature interface). Each feature
# (workbench_feature.h) is a library of its own folder; leme_gui is the main window that iterates
# them, a library so the GUI tests drive the same window the executable shows.
add_library(leme_gui_core STATIC
  field_history.cpp
  delayed_progress.cpp
  file_chooser.cpp
  frame_fields.cpp
  layout_store.cpp
  series_pen.cpp
  simulation_status.cpp
  scrolling_dock_content.cpp
  simulation_worker.cpp
  steering/steering_controller.cpp
  steering/steering_undo_command.cpp
  translations.cpp
  user_layouts.cpp
  workbench_feature.cpp
)
target_link_libraries(leme_gui_core PUBLIC leme_views leme_widgets leme_kernel leme_models Qt6::Widgets
                      PRIVATE leme_warnings)

# leme_gui_feature(FOLDER sources...): the feature in app/gui/FOLDER, as leme_gui_FOLDER.
function(leme_gui_feature folder)
  list(TRANSFORM ARGN PREPEND ${folder}/)
  add_library(leme_gui_${folder} STATIC ${ARGN})
  target_link_libraries(leme_gui_${folder} PUBLIC leme_gui_core PRIVATE leme_warnings)
endfunction()

leme_gui_feature(plots plot_chart_view.cpp plot_docks.cpp plot_panel.cpp plots_feature.cpp)
target_link_libraries(leme_gui_plots PUBLIC Qt6::Charts)
leme_gui_feature(views3d albedo_layer_source.cpp view_3d_holder.cpp view_inputs.cpp
                 view_inputs_panel.cpp views_3d_feeder.cpp views3d_feature.cpp)
target_link_libraries(leme_gui_views3d PUBLIC leme_views3d)
leme_gui_feature(binding binding_manager.cpp bindings_feature.cpp field_binding.cpp
                 linkage_dialog.cpp)
leme_gui_feature(history history_feature.cpp history_panel.cpp session_controller.cpp
                 span_bar_delegate.cpp)
leme_gui_feature(breakpoints breakpoints_dialog.cpp breakpoints_feature.cpp)
leme_gui_feature(serial_obc serial_obc_feature.cpp serial_obc_panel.cpp)
leme_gui_feature(scheduler scheduler_feature.cpp scheduler_panel.cpp scheduler_plot.cpp
                 scheduler_reading.cpp thread_lane.cpp thread_lanes.cpp)
target_link_libraries(leme_gui_scheduler PUBLIC Qt6::Charts)
leme_gui_feature(thermal thermal_feature.cpp thermal_panel.cpp)
leme_gui_feature(scripts python_highlighter.cpp script_editor.cpp scripts_feature.cpp
                 scripts_panel.cpp)
# Share (issue 19): the remote steering server on the running simulation, with a QR code.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LEME_QRENCODE REQUIRED IMPORTED_TARGET libqrencode)
leme_gui_feature(share qr_code.cpp share_feature.cpp share_panel.cpp)
target_link_libraries(leme_gui_share PUBLIC leme_remote PRIVATE PkgConfig::LEME_QRENCODE)

add_library(leme_gui STATIC dock_arrangement.cpp main_window.cpp screenshot_run.cpp)
target_link_libraries(leme_gui PUBLIC leme_gui_core leme_gui_plots leme_gui_views3d leme_gui_binding
                      leme_gui_history leme_gui_breakpoints leme_gui_serial_obc leme_gui_scheduler
                      leme_gui_thermal leme_gui_scripts leme_gui_share PRIVATE leme_warnings)

add_executable(leme main.cpp)
target_compile_definitions(leme PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(leme PRIVATE leme_gui leme_views leme_kernel leme_models Qt6::Widgets
                      Qt6::Charts leme_warnings)

# Every user-visible string of app/gui and views/, compiled into the executable under :/i18n.
file(GLOB LEME_TRANSLATED_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/app/gui/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/*.h
     ${PROJECT_SOURCE_DIR}/app/gui/*/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/*/*.h
     ${PROJECT_SOURCE_DIR}/views/*.cpp ${PROJECT_SOURCE_DIR}/views/*.h
     ${PROJECT_SOURCE_DIR}/views/3d/*.cpp ${PROJECT_SOURCE_DIR}/views/3d/*.h)
qt_add_translations(leme
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/leme_en.ts
           ${PROJECT_SOURCE_DIR}/translations/leme_pt_BR.ts
  SOURCES ${LEME_TRANSLATED_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  RESOURCE_PREFIX /i18n)
