cmake_minimum_required(VERSION 3.20)
project(wingbeat VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WINGBEAT_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
option(WINGBEAT_ALLOW_SERIAL "Accept a Kokkos without a parallel execution space" OFF)
option(WINGBEAT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WINGBEAT_MPI "Build the MPI-decomposed lattice (src/parallel/mpi, wingbeat_mpi); off when MPI is not found" ON)
option(WINGBEAT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (for the unit tests; own build folder)" OFF)

# ---- Kokkos: pass -DKokkos_ROOT=... (scripts/setup.sh builds an OpenMP one in deps/) ----
find_package(Kokkos REQUIRED)
message(STATUS "wingbeat: Kokkos ${Kokkos_VERSION} from ${Kokkos_DIR}, devices: ${Kokkos_DEVICES}")
set(_wb_parallel "")
foreach(_dev IN ITEMS CUDA HIP SYCL OPENMPTARGET OPENMP THREADS)
  if(_dev IN_LIST Kokkos_DEVICES)
    list(APPEND _wb_parallel ${_dev})
  endif()
endforeach()
if(_wb_parallel)
  list(GET _wb_parallel 0 WINGBEAT_EXEC_SPACE)
  message(STATUS "wingbeat: default execution space ${WINGBEAT_EXEC_SPACE}")
elseif(WINGBEAT_ALLOW_SERIAL)
  set(WINGBEAT_EXEC_SPACE SERIAL)
  message(WARNING "wingbeat: Kokkos has only the Serial backend; running single-threaded as requested")
else()
  message(FATAL_ERROR
    "wingbeat: the Kokkos at ${Kokkos_DIR} has no parallel backend (devices: ${Kokkos_DEVICES}). "
    "Debian's libtrilinos-kokkos-dev is Serial-only: run scripts/setup.sh, which builds an OpenMP "
    "Kokkos into deps/kokkos-install, or pass -DKokkos_ROOT=<your Kokkos>. "
    "Add -DWINGBEAT_ALLOW_SERIAL=ON to accept a Serial-only build.")
endif()

find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
if(WINGBEAT_MPI)
  enable_language(C)  # VTK::mpi (the parallel VTK writer, src/parallel/VtkRanks.cpp) links MPI::MPI_C
  find_package(MPI COMPONENTS C CXX)
  if(MPI_CXX_FOUND AND MPI_C_FOUND)
    message(STATUS "wingbeat: MPI ${MPI_CXX_VERSION} found, building wingbeat_mpi (-DWINGBEAT_MPI=OFF builds without)")
  else()
    message(STATUS "wingbeat: MPI not found, building without it (scripts/setup.sh installs libopenmpi-dev)")
    set(WINGBEAT_MPI OFF)
  endif()
endif()

add_library(wingbeat_options INTERFACE)
target_compile_options(wingbeat_options INTERFACE -Wall -Wextra -Wno-unknown-pragmas)
if(WINGBEAT_NATIVE AND NOT WINGBEAT_EXEC_SPACE STREQUAL "CUDA")
  target_compile_options(wingbeat_options INTERFACE $<$<CONFIG:Release,RelWithDebInfo>:-march=native>)
endif()
target_compile_options(wingbeat_options INTERFACE $<$<CONFIG:Release>:-O3>)
if(WINGBEAT_SANITIZE)
  # every wingbeat target links wingbeat_options (through wingbeat_kernels), so the whole
  # program, tests included, is instrumented; Kokkos itself is not (its own build)
  target_compile_options(wingbeat_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(wingbeat_options INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(kernels)
add_subdirectory(geometry)
add_subdirectory(coupling)
add_subdirectory(output)
add_subdirectory(src)

if(WINGBEAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
