# Tests of models/dynamics: leme_test(NAME model sources...)
leme_test(test_dynamics model
  models/dynamics/test_orbit.cpp
  models/dynamics/test_attitude.cpp
  models/dynamics/test_reaction_wheels.cpp
  models/dynamics/test_sensors.cpp
  models/dynamics/test_persistence.cpp
)
