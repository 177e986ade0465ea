# geometry/: planforms, surface meshes, closed bodies, poses, link-surface intersection,
# mass properties. Host code in the library; device kernels are header templates
# (FindLinks.hpp, SolidMask.hpp, StaticLinks.hpp) instantiated by their callers.
add_library(wingbeat_geometry STATIC
  AreaMoments.cpp
  Polygon.cpp
  PolygonCsv.cpp
  ChordLaw.cpp
  TriangleMesh.cpp
  MeshIo.cpp
  Planform.cpp
  MassProperties.cpp
  Shape.cpp
  ClosedMeshBody.cpp)
target_include_directories(wingbeat_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wingbeat_geometry PUBLIC wingbeat_kernels Eigen3::Eigen fmt::fmt)
