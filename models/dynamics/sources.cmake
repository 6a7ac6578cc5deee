# Sources of models/dynamics (and the dynamics-state sensors), relative to models/.
target_sources(leme_models PRIVATE
  dynamics/register_dynamics.cpp
)
