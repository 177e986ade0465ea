# src/: the moving-body flow solver wiring (flow/), case files (case/), runs (run/),
# validation cases (validate/), benchmarks (bench/) and the command line (cli/, main.cpp).
# Every .cpp below src/ except main.cpp belongs to the core library; the folders say what each
# owns (flow/, case/, run/, validate/, cli/, bench/; see README "Layout").
file(GLOB_RECURSE WINGBEAT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM WINGBEAT_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
list(FILTER WINGBEAT_CORE_SOURCES EXCLUDE REGEX "/parallel/mpi/main.cpp$")  # wingbeat_mpi's entry point
if(NOT WINGBEAT_MPI)
  list(FILTER WINGBEAT_CORE_SOURCES EXCLUDE REGEX "/parallel/mpi/")  # the MPI pieces need MPI
endif()
add_library(wingbeat_core STATIC ${WINGBEAT_CORE_SOURCES})
if(WINGBEAT_MPI)
  # decomposed runs (src/parallel/mpi/, `mpirun -np N wingbeat run`): MPI is part of the core
  target_link_libraries(wingbeat_core PUBLIC MPI::MPI_CXX)
  # a flow snapshot in pieces, one per rank (src/parallel/VtkRanks.cpp): VTK's MPI controller
  find_package(VTK REQUIRED COMPONENTS ParallelMPI)
  target_link_libraries(wingbeat_core PRIVATE VTK::ParallelMPI)
  target_compile_definitions(wingbeat_core PUBLIC WINGBEAT_HAVE_MPI=1)
endif()
# the plot command finds output/plot_*.py in the source tree through WINGBEAT_SOURCE_DIR
set_source_files_properties(cli/PlotCommand.cpp PROPERTIES COMPILE_DEFINITIONS WINGBEAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(wingbeat_core PUBLIC Threads::Threads)
target_link_libraries(wingbeat_core PUBLIC wingbeat_kernels wingbeat_geometry wingbeat_coupling wingbeat_output fmt::fmt tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json)

add_executable(wingbeat main.cpp)
target_link_libraries(wingbeat PRIVATE wingbeat_core CLI11::CLI11)
set_target_properties(wingbeat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_subdirectory(parallel)
