// Implements: the device (POD, trivially copyable) form of a rigid-body pose and motion:
//   X = R x_b + T               (body frame Fb -> lattice frame, metres)
//   v(X) = V + omega × (X - x_O) (rigid velocity field, m/s; omega in rad/s)
// with R, V, omega, x_O expressed in the lattice frame. Built on the host from RigidMotion
// (geometry/Pose.hpp). Units: SI. Test: tests/geometry/test_Pose.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <type_traits>

namespace wingbeat::geometry {

struct RigidMotionPod {
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  ///< body -> lattice rotation
  double T[3] = {0, 0, 0};      ///< m, body origin O in the lattice frame
  double V[3] = {0, 0, 0};      ///< m/s, velocity of the reference point x_O
  double omega[3] = {0, 0, 0};  ///< rad/s, angular velocity (lattice frame)
  double xO[3] = {0, 0, 0};     ///< m, reference point of V (usually = T)

  KOKKOS_INLINE_FUNCTION void toLattice(const double xb[3], double X[3]) const {
    for (int r = 0; r < 3; ++r) X[r] = R[r][0] * xb[0] + R[r][1] * xb[1] + R[r][2] * xb[2] + T[r];
  }
  KOKKOS_INLINE_FUNCTION void toBody(const double X[3], double xb[3]) const {
    const double d[3] = {X[0] - T[0], X[1] - T[1], X[2] - T[2]};
    for (int r = 0; r < 3; ++r) xb[r] = R[0][r] * d[0] + R[1][r] * d[1] + R[2][r] * d[2];
  }
  KOKKOS_INLINE_FUNCTION void velocityAt(const double X[3], double v[3]) const {
    const double r[3] = {X[0] - xO[0], X[1] - xO[1], X[2] - xO[2]};
    v[0] = V[0] + omega[1] * r[2] - omega[2] * r[1];
    v[1] = V[1] + omega[2] * r[0] - omega[0] * r[2];
    v[2] = V[2] + omega[0] * r[1] - omega[1] * r[0];
  }
};
static_assert(std::is_trivially_copyable_v<RigidMotionPod>);
static_assert(std::is_standard_layout_v<RigidMotionPod>);

}  // namespace wingbeat::geometry
