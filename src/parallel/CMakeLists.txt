# src/parallel/: the MPI decomposition. SlabSplit.cpp, ScalingProjection.cpp and Ranks.cpp (no MPI
# without WINGBEAT_MPI) and, with WINGBEAT_MPI, the pieces in mpi/ are part of wingbeat_core
# (src/CMakeLists.txt); mpi/main.cpp is the wingbeat_mpi executable (Taylor-Green check and
# bench, scaling projection).
if(NOT WINGBEAT_MPI)
  return()
endif()
add_executable(wingbeat_mpi mpi/main.cpp)
target_link_libraries(wingbeat_mpi PRIVATE wingbeat_core CLI11::CLI11)
set_target_properties(wingbeat_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
