# tests/: GoogleTest suites mirroring the source folders. Test bodies are free functions
# templated on the execution space (Cabana style); Kokkos is initialised in test_main.cpp
# only after GoogleTest has handled --gtest_list_tests (keeps Kokkos' warnings out of
# gtest_discover_tests).
find_package(GTest REQUIRED)
include(GoogleTest)

function(wingbeat_test_suite name label)
  add_executable(${name} test_main.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE wingbeat_core wingbeat_geometry wingbeat_coupling wingbeat_output GTest::gtest)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE WINGBEAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             WINGBEAT_BINARY="$<TARGET_FILE:wingbeat>")
  add_dependencies(${name} wingbeat)
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${label} TIMEOUT 900
               ENVIRONMENT OMP_PROC_BIND=false)
endfunction()

file(GLOB WINGBEAT_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernels/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/geometry/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/coupling/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/output/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/flow/test_*.cpp)
wingbeat_test_suite(wingbeat_tests unit ${WINGBEAT_UNIT_TESTS})

file(GLOB WINGBEAT_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/test_*.cpp)
if(WINGBEAT_VALIDATION_TESTS)
  wingbeat_test_suite(wingbeat_validation_tests validation ${WINGBEAT_VALIDATION_TESTS})
endif()

if(WINGBEAT_MPI)
  add_subdirectory(parallel)
endif()
