// Implements: upload of a host list of cell (or row) indices, built once at set-up, into a
// device view of the given memory space. Units: none (indices).
#pragma once
#include <Kokkos_Core.hpp>
#include <cstddef>
#include <string>
#include <vector>

namespace wingbeat::kernels {

template <class MemSpace>
Kokkos::View<int*, MemSpace> toDevice(const std::string& label, const std::vector<int>& host) {
  Kokkos::View<int*, MemSpace> v(label, host.size());
  auto h = Kokkos::create_mirror_view(v);
  for (std::size_t i = 0; i < host.size(); ++i) h(i) = host[i];
  Kokkos::deep_copy(v, h);
  return v;
}

}  // namespace wingbeat::kernels
