# Simulation models (no Qt). testing/ holds the kernel's own test models; the spacecraft models
# (environment, dynamics, sensors, power, obc, thermal, hitl) join this library.
add_library(leme_models STATIC
  register_models.cpp
  testing/counter.cpp
  testing/gain.cpp
  testing/gain_chain.cpp
  testing/harmonic_oscillator.cpp
  testing/spinner.cpp
)
target_link_libraries(leme_models PUBLIC leme_kernel PRIVATE leme_warnings)

# Each area lists its own sources.
include(dynamics/sources.cmake)
include(environment/sources.cmake)
include(illumination/sources.cmake)
include(obc/sources.cmake)
include(hitl/sources.cmake)
include(thermal/sources.cmake)
include(obc/firmware/firmware.cmake)
