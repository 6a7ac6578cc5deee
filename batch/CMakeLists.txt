# leme-batch: sweeps and Monte Carlo over MPI ranks, results in HDF5 (docs/batch.md). Qt-free;
# needs MPI (C bindings) and leme_hdf5. Without either the rest of Leme builds.
find_package(MPI COMPONENTS C)
if(NOT MPI_C_FOUND OR NOT TARGET leme_hdf5)
  message(STATUS "leme-batch is not built: it needs MPI and HDF5 "
                 "(apt-get install libopenmpi-dev openmpi-bin libhdf5-dev)")
  return()
endif()
add_library(leme_batch STATIC mpi_batch.cpp progress.cpp random_draw.cpp results_writer.cpp
  run_executor.cpp run_record.cpp run_store.cpp sweep.cpp)
target_link_libraries(leme_batch PUBLIC leme_hdf5 leme_kernel MPI::MPI_C Threads::Threads
  PRIVATE leme_warnings)
# The C API only: without these <mpi.h> pulls in the deprecated C++ bindings (and their library).
target_compile_definitions(leme_batch PUBLIC OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
add_executable(leme-batch leme_batch.cpp)
target_link_libraries(leme-batch PRIVATE leme_batch leme_models leme_warnings)
# Beside leme-cli, where scripts/env.sh puts the build on PATH.
set_target_properties(leme-batch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
