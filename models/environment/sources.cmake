# Sources of models/environment (and the magnetometer), relative to models/.
target_sources(leme_models PRIVATE
  environment/register_environment.cpp
)
