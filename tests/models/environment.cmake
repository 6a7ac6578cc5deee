# Tests of models/environment: leme_test(NAME model sources...)
leme_test(test_environment model
  models/environment/test_eclipse.cpp
  models/environment/test_frame_rotation.cpp
  models/environment/test_geomag_dipole.cpp
  models/environment/test_magnetometer.cpp
  models/environment/test_monitor.cpp
  models/environment/test_registration.cpp
  models/environment/test_sun.cpp
  models/environment/test_sun_irradiance.cpp
)
