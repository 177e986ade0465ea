# src/parallel/: the MPI decomposition. SlabSplit.cpp (no MPI) is part of wingbeat_core; the
# MPI pieces in mpi/ form wingbeat_parallel and the wingbeat_mpi executable, built only with
# WINGBEAT_MPI (top-level CMakeLists.txt).
if(NOT WINGBEAT_MPI)
  return()
endif()
add_library(wingbeat_parallel STATIC mpi/HaloExchange.cpp mpi/MpiTaylorGreen.cpp)
target_link_libraries(wingbeat_parallel PUBLIC wingbeat_core MPI::MPI_CXX)
add_executable(wingbeat_mpi mpi/main.cpp)
target_link_libraries(wingbeat_mpi PRIVATE wingbeat_parallel CLI11::CLI11)
set_target_properties(wingbeat_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
