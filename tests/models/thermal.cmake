# Tests of models/thermal (thesis 6.12): leme_test(NAME model sources...)
leme_test(test_thermal model
  models/thermal/test_thermal_description.cpp
  models/thermal/test_thermal_closed_forms.cpp
  models/thermal/test_thermal_bar.cpp
  models/thermal/test_thermal_scenario.cpp
  models/thermal/test_thermal_earth.cpp
)
