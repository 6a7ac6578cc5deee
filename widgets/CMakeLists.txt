# Steering widgets (issue 7): a Qt library that does not include the kernel. The application
# translates kernel field metadata into steering_value.h descriptions.
add_library(leme_widgets STATIC
  analemma_widget.cpp
  cached_disc.cpp
  irradiance_widget.cpp
  keplerian_elements.cpp
  knob_widget.cpp
  orbital_elements_widget.cpp
  orthographic_view.cpp
  quaternion_widget.cpp
  readout_label.cpp
  slider_widget.cpp
  sphere_painter.cpp
  steering_value.cpp
  sun_ephemeris.cpp
  toggle_widget.cpp
  torque_pad_widget.cpp
  vector3d_widget.cpp
  widget_factory.cpp)
target_include_directories(leme_widgets PUBLIC ${PROJECT_SOURCE_DIR})  # "widgets/knob_widget.h"
target_link_libraries(leme_widgets PUBLIC Qt6::Widgets Qt6::Gui PRIVATE leme_warnings)
# Q_SIGNALS / Q_SLOTS / Q_EMIT only, so the widgets build into programs that, like Leme, keep
# the bare words signals, slots and emit free (they collide with other libraries' names).
target_compile_definitions(leme_widgets PUBLIC QT_NO_KEYWORDS)
