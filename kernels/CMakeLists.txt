# kernels/: header-only Kokkos kernels (lattice, collision, streaming, boundaries).
add_library(wingbeat_kernels INTERFACE)
target_include_directories(wingbeat_kernels INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(wingbeat_kernels INTERFACE Kokkos::kokkos wingbeat_options)
