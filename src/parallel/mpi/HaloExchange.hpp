// Implements: the non-blocking MPI exchange of the two z-face buffers of a slab with its lower
// and upper neighbours on a periodic ring of ranks (MPI_Irecv / MPI_Isend, then MPI_Waitall),
// so the caller updates its interior cells between begin() and finish(). With one rank both
// neighbours are the rank itself; with two, lower = upper and the tags tell the faces apart.
// Buffers are host memory (the caller stages device buffers). Units: none (values, bytes).
// Test: tests/parallel (ctest label mpi, through SlabLattice)
#pragma once
#include <mpi.h>
#include <array>
#include <cstddef>

namespace wingbeat::parallel {

/// The MPI datatype of float and double.
template <class T>
MPI_Datatype mpiType();
template <>
inline MPI_Datatype mpiType<float>() { return MPI_FLOAT; }
template <>
inline MPI_Datatype mpiType<double>() { return MPI_DOUBLE; }

class HaloExchange {
 public:
  HaloExchange(MPI_Comm comm, int lower, int upper) : comm_(comm), lower_(lower), upper_(upper) {}

  /// Posts the receives into fromLower / fromUpper and the sends of toLower / toUpper, `count`
  /// values each. The buffers must stay untouched until finish().
  void begin(const void* toLower, const void* toUpper, void* fromLower, void* fromUpper, int count,
             MPI_Datatype type);
  /// The same with a count per buffer (overlaps of different depth on the two sides; a count of
  /// 0 posts nothing for that buffer).
  void begin(const void* toLower, int nToLower, const void* toUpper, int nToUpper, void* fromLower, int nFromLower,
             void* fromUpper, int nFromUpper, MPI_Datatype type);
  /// Lets MPI progress the transfers (MPI_Testall) without waiting.
  void progress();
  /// Waits for the four transfers; throws std::runtime_error on an MPI error.
  void finish();

 private:
  MPI_Comm comm_;
  int lower_, upper_;
  std::array<MPI_Request, 4> req_{MPI_REQUEST_NULL, MPI_REQUEST_NULL, MPI_REQUEST_NULL, MPI_REQUEST_NULL};
};

}  // namespace wingbeat::parallel
