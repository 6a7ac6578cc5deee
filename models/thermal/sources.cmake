# Sources of models/thermal (thesis 6.12: thermal networks on SUNDIALS), relative to models/.
target_sources(leme_models PRIVATE
  thermal/heater_controller.cpp
  thermal/network_description.cpp
  thermal/network_solver.cpp
  thermal/register_thermal.cpp
  thermal/thermal_network.cpp
)

# CVODE's band solver and matrices come with libsundials_cvode (models/dynamics links it); the
# KLU sparse solver is a library of its own, whose target brings KLU's headers and libraries
# (libsuitesparse-dev). Only network_solver.cpp includes SUNDIALS headers: the link is private.
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunlinsolklu)
target_link_libraries(leme_models PRIVATE SUNDIALS::sunlinsolklu_shared)
