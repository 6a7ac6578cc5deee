# Power-cut safety of every file Leme writes (issue 21): writers killed at random points, the
# survivors read back with Leme's own readers. Forks and runs leme-cli: `scenario`.
leme_test(test_power_cut scenario reliability/kill_at_random.cpp
          reliability/test_power_cut_files.cpp reliability/test_power_cut_session_recording.cpp
          reliability/test_power_cut_csv.cpp)
add_dependencies(test_power_cut leme-cli)
if(TARGET leme_hdf5)  # leme-cli writes .h5 then; read back through the HDF5 C library
  find_package(HDF5 COMPONENTS C REQUIRED)
  target_sources(test_power_cut PRIVATE reliability/test_power_cut_hdf5.cpp)
  target_include_directories(test_power_cut SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(test_power_cut PRIVATE ${HDF5_C_LIBRARIES})
endif()
# The workbench's settings through its LayoutStore (and UserLayouts), which need Qt Core only.
find_package(Qt6 6.4 QUIET COMPONENTS Core)
if(Qt6Core_FOUND)
  target_sources(test_power_cut PRIVATE reliability/test_power_cut_settings.cpp
                 ${PROJECT_SOURCE_DIR}/app/gui/layout_store.cpp
                 ${PROJECT_SOURCE_DIR}/app/gui/user_layouts.cpp)
  target_link_libraries(test_power_cut PRIVATE Qt6::Core)
endif()
