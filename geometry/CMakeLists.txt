# geometry/: planforms, surface meshes, closed bodies, poses, link-surface intersection,
# mass properties. Add sources to wingbeat_geometry (it becomes a STATIC library then).
add_library(wingbeat_geometry INTERFACE)
target_include_directories(wingbeat_geometry INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(wingbeat_geometry INTERFACE wingbeat_kernels Eigen3::Eigen fmt::fmt)
