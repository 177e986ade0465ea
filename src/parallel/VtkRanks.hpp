// Implements: the ranks of the run as a VTK process controller, for VTK's parallel writers
// (output/VtkImageLevels.hpp, writeImageLevelPieces): a vtkMPIController over MPI_COMM_WORLD,
// which wingbeat has already initialised (src/parallel/Ranks.hpp), so VTK neither initialises
// nor finalises MPI. One rank, or a build without MPI: no controller (the serial writers).
// Test: tests/parallel (ctest label mpi).
#pragma once
#include <vtkMultiProcessController.h>
#include <vtkSmartPointer.h>

namespace wingbeat::parallel {

/// The controller of the run's ranks; null with one rank or without MPI.
vtkSmartPointer<vtkMultiProcessController> vtkController();

}  // namespace wingbeat::parallel
