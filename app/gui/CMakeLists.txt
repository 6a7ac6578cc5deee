# The leme workbench (issue 6): the simulation worker thread, the main window, and the executable.
# leme_gui is a library so the GUI tests drive the same window the executable shows.
add_library(leme_gui STATIC
  binding/binding_manager.cpp
  binding/field_binding.cpp
  binding/linkage_dialog.cpp
  field_history.cpp
  history/history_panel.cpp
  history/session_controller.cpp
  history/span_bar_delegate.cpp
  layout_store.cpp
  main_window.cpp
  screenshot_run.cpp
  simulation_status.cpp
  simulation_worker.cpp
  steering/steering_controller.cpp
  steering/steering_undo_command.cpp
  thermal/thermal_panel.cpp
  translations.cpp
)
# Extra docks and dialogs: 3D views, breakpoints, plots, scheduler.
target_sources(leme_gui PRIVATE panels/albedo_layer_source.cpp panels/breakpoints_dialog.cpp
  panels/frame_fields.cpp panels/plot_chart_view.cpp panels/plot_docks.cpp panels/plot_panel.cpp
  panels/scheduler_panel.cpp panels/serial_obc_panel.cpp panels/views_3d_feeder.cpp
  panels/view_3d_holder.cpp panels/view_inputs.cpp panels/view_inputs_panel.cpp panels/workbench_panels.cpp)
target_link_libraries(leme_gui PUBLIC leme_views3d Qt6::Charts)
target_link_libraries(leme_gui PUBLIC leme_views leme_widgets leme_kernel leme_models Qt6::Widgets
                      PRIVATE leme_warnings)

add_executable(leme main.cpp)
target_compile_definitions(leme PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(leme PRIVATE leme_gui leme_views leme_kernel leme_models Qt6::Widgets
                      Qt6::Charts leme_warnings)

# Every user-visible string of app/gui and views/, compiled into the executable under :/i18n.
file(GLOB LEME_TRANSLATED_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/app/gui/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/*.h
     ${PROJECT_SOURCE_DIR}/app/gui/panels/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/panels/*.h
     ${PROJECT_SOURCE_DIR}/app/gui/binding/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/binding/*.h
     ${PROJECT_SOURCE_DIR}/app/gui/history/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/history/*.h
     ${PROJECT_SOURCE_DIR}/app/gui/steering/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/steering/*.h
     ${PROJECT_SOURCE_DIR}/app/gui/thermal/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/thermal/*.h
     ${PROJECT_SOURCE_DIR}/views/*.cpp ${PROJECT_SOURCE_DIR}/views/*.h
     ${PROJECT_SOURCE_DIR}/views/3d/*.cpp ${PROJECT_SOURCE_DIR}/views/3d/*.h)
qt_add_translations(leme
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/leme_en.ts
           ${PROJECT_SOURCE_DIR}/translations/leme_pt_BR.ts
  SOURCES ${LEME_TRANSLATED_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  RESOURCE_PREFIX /i18n)
