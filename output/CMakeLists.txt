# output/: VTK flow snapshots (overlapping AMR .vthb), wing surface (.vtp), .pvd time series,
# atomic file publication, snapshot schedule. Host code; reads host copies only (the device
# side of the fields is src/flow/FlowFields.hpp).
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML ParallelCore IOParallelXML)
add_library(wingbeat_output STATIC
  AtomicFile.cpp
  LevelSampling.cpp
  VtkImageLevels.cpp
  WingSurfaceVtp.cpp
  PvdSeries.cpp
  SnapshotSchedule.cpp
  FlowSnapshotWriter.cpp)
target_include_directories(wingbeat_output PUBLIC ${PROJECT_SOURCE_DIR})
# VTK is public: the tests read the files back with VTK's readers
target_link_libraries(wingbeat_output PUBLIC wingbeat_geometry fmt::fmt VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                      VTK::ParallelCore VTK::IOParallelXML
                      PRIVATE wingbeat_options)
