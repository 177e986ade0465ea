# src/: case loading, unit conversion, validation cases, benchmarks, CLI.
add_library(wingbeat_core STATIC
  UnitConverter.cpp
  CaseReader.cpp
  TaylorGreen.cpp
  TaylorGreenCase.cpp
  ChannelFlow.cpp
  OffsetChannel.cpp
  validate/Report.cpp
  validate/Cases.cpp
  validate/TaylorGreenValidation.cpp
  validate/PoiseuilleValidation.cpp
  validate/CouetteOffsetValidation.cpp
  validate/SphereValidation.cpp
  validate/RevolvingWingValidation.cpp
  bench/StreamTriad.cpp
  bench/LatticeBench.cpp)
# grid refinement sources (issue "Nested refined grids") are globbed so they can be added alone
file(GLOB WINGBEAT_REFINEMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/refinement/*.cpp)
target_sources(wingbeat_core PRIVATE ${WINGBEAT_REFINEMENT_SOURCES})
target_link_libraries(wingbeat_core PUBLIC wingbeat_kernels wingbeat_geometry fmt::fmt tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json)

add_executable(wingbeat main.cpp)
target_link_libraries(wingbeat PRIVATE wingbeat_core CLI11::CLI11)
set_target_properties(wingbeat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
