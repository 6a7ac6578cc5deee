# Sources of models/environment (and the magnetometer), relative to models/.
target_sources(leme_models PRIVATE
  environment/eclipse.cpp
  environment/frame_rotation.cpp
  environment/geomag_dipole.cpp
  environment/magnetometer.cpp
  environment/monitor.cpp
  environment/precession.cpp
  environment/register_environment.cpp
  environment/shadow_geometry.cpp
  environment/sidereal_time.cpp
  environment/solar_ephemeris.cpp
  environment/sun.cpp
  environment/sun_irradiance.cpp
)
