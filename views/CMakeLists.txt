# Workbench panels (issue 6): Qt widgets over the kernel's published metadata and the frames the
# simulation worker hands to the GUI thread.
add_library(leme_views STATIC
  command_sender.h
  console_command.cpp
  cached_text_delegate.cpp
  console_panel.cpp
  event_log_model.cpp
  event_log_panel.cpp
  history_line_edit.cpp
  model_tree_model.cpp
  model_tree_panel.cpp
  model_tree_structure.cpp
  simulation_frame.cpp
)
target_link_libraries(leme_views PUBLIC leme_kernel Qt6::Widgets PRIVATE leme_warnings)
# The kernel has EventManager::emit(), so Qt's emit/signals/slots macros stay off: Q_EMIT.
target_compile_definitions(leme_views PUBLIC QT_NO_KEYWORDS)

# Qt 3D attitude and orbit views (issue 8).
add_subdirectory(3d)
