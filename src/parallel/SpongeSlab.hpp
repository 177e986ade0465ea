// Implements: the absorbing layer of a whole block (kernels/boundary/Sponge.hpp) cut to the z
// planes one rank stores: the per-axis profile of the whole block, its z axis read at global
// planes first .. first + planes - 1 (wrapped, so a ghost plane across a periodic z face reads
// the plane on the other side). The decomposed flows (src/parallel/mpi/) give each rank the
// layer of the whole block, not one of its own local box, whose cut faces have none.
// Units: lattice (sigma per step). Test: tests/parallel (ctest label mpi).
#pragma once
#include <Kokkos_Core.hpp>
#include "kernels/boundary/Sponge.hpp"

namespace wingbeat::parallel {

template <class T, class Mem>
kernels::SpongeProfile<T, Mem> spongeOfPlanes(const kernels::Box& whole, const kernels::FaceSet& faces,
                                              const kernels::SpongeSpec& spec, int first, int planes) {
  auto p = kernels::makeSpongeProfile<T, Mem>(whole, faces, spec);
  auto z = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, p.axis[2]);
  Kokkos::View<T*, Mem> local("wingbeat::spongeSigmaZ", planes);
  auto h = Kokkos::create_mirror_view(local);
  const int nz = whole.nz;
  for (int q = 0; q < planes; ++q) h(q) = z(((q + first) % nz + nz) % nz);
  Kokkos::deep_copy(local, h);
  p.axis[2] = local;
  return p;
}

}  // namespace wingbeat::parallel
