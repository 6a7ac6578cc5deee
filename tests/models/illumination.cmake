# Tests of models/illumination: leme_test(NAME model sources...)
leme_test(test_illumination model
  models/illumination/test_coarse_sun_sensors.cpp
  models/illumination/test_solar_array_generator.cpp
  models/illumination/test_albedo.cpp
  models/illumination/test_sensor_albedo.cpp
  models/illumination/test_reflectivity_table.cpp
)
