// Implements: src/validate/common/OffsetChannel.hpp.
#include "src/validate/common/OffsetChannel.hpp"
#include <Kokkos_Core.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>
#include "kernels/boundary/InterpolatedBounceBack.hpp"
#include "kernels/stream/UniformLattice.hpp"
#include "src/validate/common/SteadyProfile.hpp"

namespace wingbeat {
namespace {

using Exec = Kokkos::DefaultExecutionSpace;
using Mem = Exec::memory_space;

/// One bounce-back link: fluid cell, direction, wall distance q, kernels::kLink* flags, plate.
struct Link {
  int cell, dir;
  double q;
  int flags, body;
};

/// The periodic image of the plate at `yp` closest to node y (ny nodes across).
double nearestImage(double yp, int y, int ny) {
  if (yp - y > ny / 2.0) yp -= ny;
  if (y - yp > ny / 2.0) yp += ny;
  return yp;
}

/// Every (node, direction) whose segment crosses a plate, from both sides; a link whose node
/// x_f - c_i is on the same side of both plates is flagged kLinkSecondNode.
std::vector<Link> plateLinks(const kernels::Box& box, int ny, const double plate[2]) {
  auto crosses = [&](double y0, double y1, double yp) { return (y0 - yp) * (y1 - yp) < 0 || y1 == yp; };
  std::vector<Link> host;
  for (int y = 0; y < ny; ++y)
    for (int n = 0; n < 27; ++n) {
      const int cy = kernels::D3Q27::cy(n);
      if (cy == 0) continue;
      for (int b = 0; b < 2; ++b) {
        const double yp = nearestImage(plate[b], y, ny);
        if (!crosses(y, y + cy, yp)) continue;
        const double q = (yp - y) / cy;
        int flags = 0;
        bool second = true;
        for (int bb = 0; bb < 2; ++bb) {
          const double yq = nearestImage(plate[bb], y, ny);
          if (crosses(y, y - cy, yq) || double(y - cy) == yq) second = false;
        }
        if (second) flags |= kernels::kLinkSecondNode;
        host.push_back({box.index(0, y, 0), n, q, flags, b});
      }
    }
  return host;
}

/// The links on the device, each with the velocity of its plate (lattice units).
kernels::BoundaryLinks<Mem> uploadLinks(const std::vector<Link>& host, const double uPlate[2][3]) {
  kernels::BoundaryLinks<Mem> links(int(host.size()) + 1);
  auto c = Kokkos::create_mirror_view(links.cell);
  auto d = Kokkos::create_mirror_view(links.dir);
  auto q = Kokkos::create_mirror_view(links.q);
  auto u = Kokkos::create_mirror_view(links.uw);
  auto f = Kokkos::create_mirror_view(links.flags);
  auto b = Kokkos::create_mirror_view(links.body);
  for (std::size_t l = 0; l < host.size(); ++l) {
    c(l) = host[l].cell;
    d(l) = host[l].dir;
    q(l) = host[l].q;
    f(l) = host[l].flags;
    b(l) = host[l].body;
    for (int k = 0; k < 3; ++k) u(l, k) = uPlate[host[l].body][k];
  }
  Kokkos::deep_copy(links.cell, c);
  Kokkos::deep_copy(links.dir, d);
  Kokkos::deep_copy(links.q, q);
  Kokkos::deep_copy(links.uw, u);
  Kokkos::deep_copy(links.flags, f);
  Kokkos::deep_copy(links.body, b);
  Kokkos::deep_copy(links.count, int(host.size()));
  return links;
}

template <class T>
OffsetChannelResult run(const OffsetChannelSetup& s) {
  const int ny = int(std::ceil(s.height)) + s.outside + 2;
  kernels::Box box{1, ny, 1};
  const double ya = 1.0 + s.qa, yb = ya + s.height;
  const double plate[2] = {ya, yb};
  const double nu = (s.tau - 0.5) / 3.0;
  double force[3] = {0, 0, 0};
  double uPlate[2][3] = {{0, 0, 0}, {0, 0, 0}};
  if (s.couette) uPlate[1][0] = s.uMax;
  else force[0] = 8.0 * nu * s.uMax / (s.height * s.height);

  const std::vector<Link> host = plateLinks(box, ny, plate);
  kernels::BoundaryLinks<Mem> links = uploadLinks(host, uPlate);
  Kokkos::View<T*, Mem> fb("wingbeat::fb", links.capacity());
  kernels::BodyLoadFrame frame;
  frame.count = 2;
  kernels::BodyLoads loads[2];

  kernels::UniformLattice<T, Exec> lat(box, kernels::FaceSet{}, s.collision);
  kernels::MacroFields<Mem> macro(box.cells(), false);
  const double rest[3] = {0, 0, 0};
  kernels::initUniform<T>(lat.space(), lat.state(), 1.0, rest);
  kernels::CollisionParams<T> p;
  p.omega = T(1.0 / s.tau);
  for (int d = 0; d < 3; ++d) p.force[d] = T(force[d]);
  auto boundary = [&](typename kernels::UniformLattice<T, Exec>::field_type& a) {
    kernels::bounceValues<T>(lat.space(), a, links, fb, frame, loads);
    kernels::scatterBounceValues<T>(lat.space(), a, links, fb);
  };

  auto exact = [&](double y) {
    return s.couette ? s.uMax * (y - ya) / s.height : force[0] / (2 * nu) * (y - ya) * (yb - y);
  };
  OffsetChannelResult r;
  r.links = int(host.size());
  r.complementHeight = ny - s.height;
  const auto prof = runToSteadyProfile<T>(lat, macro, force, ny, s.tolerance * s.uMax, s.maxSteps,
                                          [&] { lat.step(p, boundary); });
  r.steps = prof.steps;
  r.converged = prof.converged;
  double num = 0, den = 0;
  for (int y = 0; y < ny; ++y) {
    if (y <= ya || y >= yb) continue;
    const double e = prof.ux[y] - exact(y);
    num += e * e;
    den += exact(y) * exact(y);
  }
  r.l2Error = std::sqrt(num / den);
  if (!s.couette) r.wallForceRatio = (loads[0].force[0] + loads[1].force[0]) / (force[0] * ny);
  r.couetteForce = loads[0].force[0];
  return r;
}

}  // namespace

OffsetChannelResult runOffsetChannel(const OffsetChannelSetup& s) {
  return withPrecision(s.precision, [&](auto t) { return run<decltype(t)>(s); });
}

}  // namespace wingbeat
