// Implements: the absorbing layer of a whole block (kernels/boundary/Sponge.hpp) cut to the
// planes one rank stores along its cut axis: the per-axis profile of the whole block, the cut
// axis read at global planes first .. first + planes - 1 (wrapped, so a ghost plane across a
// periodic face reads the plane on the other side). The decomposed flows (src/parallel/mpi/) give each rank the
// layer of the whole block, not one of its own local box, whose cut faces have none.
// Units: lattice (sigma per step). Test: tests/parallel (ctest label mpi).
#pragma once
#include <Kokkos_Core.hpp>
#include "kernels/boundary/Sponge.hpp"

namespace wingbeat::parallel {

template <class T, class Mem>
kernels::SpongeProfile<T, Mem> spongeOfPlanes(const kernels::Box& whole, const kernels::FaceSet& faces,
                                              const kernels::SpongeSpec& spec, int first, int planes,
                                              int axis = 2) {
  auto p = kernels::makeSpongeProfile<T, Mem>(whole, faces, spec);
  auto z = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, p.axis[axis]);
  Kokkos::View<T*, Mem> local("wingbeat::spongeSigmaCut", planes);
  auto h = Kokkos::create_mirror_view(local);
  const int n = axis == 0 ? whole.nx : axis == 1 ? whole.ny : whole.nz;
  for (int q = 0; q < planes; ++q) h(q) = z(((q + first) % n + n) % n);
  Kokkos::deep_copy(local, h);
  p.axis[axis] = local;
  return p;
}

}  // namespace wingbeat::parallel
