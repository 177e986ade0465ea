// Implements: src/parallel/VtkRanks.hpp.
#include "src/parallel/VtkRanks.hpp"
#include "src/parallel/Ranks.hpp"
#if defined(WINGBEAT_HAVE_MPI)
#include <vtkMPIController.h>
#endif

namespace wingbeat::parallel {

vtkSmartPointer<vtkMultiProcessController> vtkController() {
#if defined(WINGBEAT_HAVE_MPI)
  if (worldSize() > 1) {
    auto c = vtkSmartPointer<vtkMPIController>::New();
    c->Initialize(nullptr, nullptr, /*initializedExternally=*/1);
    return c;
  }
#endif
  return nullptr;
}

}  // namespace wingbeat::parallel
