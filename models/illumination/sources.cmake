# Sources of models/illumination (albedo, coarse Sun sensors, solar arrays), relative to models/.
target_sources(leme_models PRIVATE
  illumination/register_illumination.cpp
)
