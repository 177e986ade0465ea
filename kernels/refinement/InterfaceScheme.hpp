// Implements: the choice of coarse-fine coupling of the nested grids (GridHierarchy.hpp):
// Rescaled, the default (Dupuis & Chopard 2003 / Lagrava et al. 2012 non-equilibrium
// rescaling, interpolation in space and time, coarse level first; LagravaInterface.hpp), or
// Rohde (Rohde et al. 2006 volumetric packets, mass conservative to round-off, first-order
// packet error; RohdeInterface.hpp). Kokkos-free so case loading can name it.
#pragma once
#include <stdexcept>
#include <string>

namespace wingbeat::kernels::refinement {

enum class InterfaceScheme { Rescaled, Rohde };

inline InterfaceScheme interfaceFromName(const std::string& s) {
  if (s == "rescaled") return InterfaceScheme::Rescaled;
  if (s == "rohde") return InterfaceScheme::Rohde;
  throw std::invalid_argument("unknown refinement interface '" + s + "' (rescaled, rohde)");
}
inline const char* interfaceName(InterfaceScheme s) { return s == InterfaceScheme::Rohde ? "rohde" : "rescaled"; }

}  // namespace wingbeat::kernels::refinement
