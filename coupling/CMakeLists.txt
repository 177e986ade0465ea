# coupling/: kinematics, hinge, pitch dynamics, derived quantities, aerodynamic backends
# interface, FSI time marching (host code, SI units). Add sources to wingbeat_coupling.
add_library(wingbeat_coupling INTERFACE)
target_include_directories(wingbeat_coupling INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(wingbeat_coupling INTERFACE Eigen3::Eigen fmt::fmt)
