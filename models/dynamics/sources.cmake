# Sources of models/dynamics (and the dynamics-state sensors), relative to models/.
target_sources(leme_models PRIVATE
  dynamics/register_dynamics.cpp
  dynamics/rk4_solver.cpp
  dynamics/cvode_solver.cpp
  dynamics/kepler_orbit.cpp
  dynamics/sc_dynamics.cpp
  dynamics/reaction_wheels.cpp
  dynamics/gaussian_noise.cpp
  dynamics/gyro.cpp
  dynamics/star_tracker.cpp
  dynamics/gps.cpp
)

# SUNDIALS CVODE (Debian libsundials-dev 6.4): only cvode_solver.cpp includes its headers, so the
# link is private. /usr/include is a system directory, so its headers raise no project warnings.
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial)
target_link_libraries(leme_models PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
