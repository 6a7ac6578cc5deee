# Sources of models/illumination (albedo, coarse Sun sensors, solar arrays), relative to models/.
target_sources(leme_models PRIVATE
  illumination/albedo.cpp
  illumination/albedo_grid.cpp
  illumination/coarse_sun_sensor.cpp
  illumination/css_assembly_shadow.cpp
  illumination/reflectivity_table.cpp
  illumination/register_illumination.cpp
  illumination/solar_array_generator.cpp
  illumination/solar_panel_geometry.cpp
)
# The reflectivity tables are found through this path (the fields can only carry numbers).
target_compile_definitions(leme_models PRIVATE LEME_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
