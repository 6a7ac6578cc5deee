# Widget tests (Qt Test, offscreen): one program, one CTest test per widget (the test class name
# selects it: `test_widgets KnobWidgetTest`). Screenshots go to $LEME_WIDGET_SCREENSHOTS (or the
# temporary directory) as widgets-<name>.png.
set(LEME_WIDGET_TEST_CLASSES
  Vector3DWidgetTest QuaternionWidgetTest KnobWidgetTest SliderWidgetTest ToggleWidgetTest
  OrbitalElementsWidgetTest AnalemmaWidgetTest IrradianceWidgetTest TorquePadWidgetTest
  WidgetFactoryTest CachedDiscTest ReadoutLabelTest)

add_executable(test_widgets
  widgets/widget_test_support.cpp
  widgets/test_cached_disc.cpp
  widgets/test_analemma_widget.cpp
  widgets/test_irradiance_widget.cpp
  widgets/test_knob_widget.cpp
  widgets/test_orbital_elements_widget.cpp
  widgets/test_quaternion_widget.cpp
  widgets/test_readout_label.cpp
  widgets/test_slider_widget.cpp
  widgets/test_toggle_widget.cpp
  widgets/test_torque_pad_widget.cpp
  widgets/test_vector3d_widget.cpp
  widgets/test_widget_factory.cpp)
target_link_libraries(test_widgets PRIVATE leme_widgets Qt6::Test leme_warnings)

foreach(test_class IN LISTS LEME_WIDGET_TEST_CLASSES)
  add_test(NAME widgets.${test_class} COMMAND test_widgets ${test_class})
  set_tests_properties(widgets.${test_class} PROPERTIES
    LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()
