# Sources of models/obc (the on-board software), relative to models/.
target_sources(leme_models PRIVATE
  obc/register_obc.cpp
)
