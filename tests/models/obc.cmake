# Tests of models/obc: leme_test(NAME model sources...)
leme_test(test_obc model
  models/obc/test_sun_determination.cpp
  models/obc/test_attitude_determination.cpp
  models/obc/test_attitude_control.cpp
  models/obc/test_fdir.cpp
  models/obc/test_obc_models.cpp
  models/obc/test_table_6_4.cpp
  models/obc/test_sun_pointing.cpp
  models/obc/test_sag_fdir.cpp
)
# The algorithm tests call the flight core directly; its float build must compile cleanly too.
target_link_libraries(test_obc PRIVATE leme_flight)
add_dependencies(test_obc leme_flight_float)
