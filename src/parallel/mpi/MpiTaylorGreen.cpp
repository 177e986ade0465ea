#include "src/parallel/mpi/MpiTaylorGreen.hpp"
#include <Kokkos_Core.hpp>
#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include "kernels/lattice/Macroscopic.hpp"
#include "kernels/lattice/Math.hpp"
#include "kernels/stream/UniformLattice.hpp"
#include "src/parallel/mpi/SlabLattice.hpp"

namespace wingbeat::parallel {

namespace {

using Exec = Kokkos::DefaultExecutionSpace;
using Mem = Exec::memory_space;

/// The Taylor-Green state into `pdf`: local plane z is global plane (z + zShift) mod nz.
template <class T>
void initTaylorGreen(kernels::PdfField<T, Mem>& pdf, const kernels::Box& global, int zShift,
                     const MpiTaylorGreenOptions& o) {
  const kernels::Box b = pdf.box;
  kernels::MacroFields<Mem> m(b.cells(), true);
  Kokkos::deep_copy(m.rho, 1.0);
  auto u = m.u;
  auto g = m.gradU;
  const double u0 = o.u0, kx = 2 * M_PI / global.nx, ky = 2 * M_PI / global.ny, kz = 2 * M_PI / global.nz;
  const int nz = global.nz;
  Kokkos::parallel_for(
      "wingbeat::MpiTaylorGreenInit", Kokkos::RangePolicy<Exec>(0, b.cells()), KOKKOS_LAMBDA(int c) {
        const int x = c % b.nx, y = (c / b.nx) % b.ny, z = ((c / (b.nx * b.ny) + zShift) % nz + nz) % nz;
        using kernels::math::cos;
        using kernels::math::sin;
        const double sx = sin(kx * x), cx = cos(kx * x), sy = sin(ky * y), cy = cos(ky * y);
        const double sz = sin(kz * z), cz = cos(kz * z);
        u(c, 0) = u0 * sx * cy * cz;
        u(c, 1) = -u0 * cx * sy * cz;
        u(c, 2) = 0.0;
        // du_a/dx_b at 3a + b
        g(c, 0) = u0 * kx * cx * cy * cz, g(c, 1) = -u0 * ky * sx * sy * cz, g(c, 2) = -u0 * kz * sx * cy * sz;
        g(c, 3) = u0 * kx * sx * sy * cz, g(c, 4) = -u0 * ky * cx * cy * cz, g(c, 5) = u0 * kz * cx * sy * sz;
        g(c, 6) = 0.0, g(c, 7) = 0.0, g(c, 8) = 0.0;
      });
  kernels::initFromMacro<T>(Exec{}, pdf, m, o.tau);
  Kokkos::fence();
}

/// This rank's own planes, direction-major ([n][cell of its planes]), on the host.
template <class T>
std::vector<T> ownPlanes(const SlabLattice<T, Exec>& lat) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, lat.state().storage);
  const std::size_t plane = std::size_t(lat.localBox().nx) * lat.localBox().ny, own = plane * lat.slab().planes;
  std::vector<T> out(27 * own);
  const T* base = h.data() + kernels::PdfField<T, Mem>::guard;
  for (int n = 0; n < 27; ++n) std::memcpy(out.data() + n * own, base + n * lat.state().stride + plane, own * sizeof(T));
  return out;
}

/// Gathers every rank's planes on rank 0 and compares them bit for bit with the single-process
/// lattice after the same steps (run on rank 0 only).
template <class T>
void verifyAgainstOneProcess(MPI_Comm comm, const SlabLattice<T, Exec>& lat, const std::vector<Slab>& slabs,
                             const MpiTaylorGreenOptions& o, MpiTaylorGreenReport& r) {
  const std::vector<T> mine = ownPlanes(lat);
  const std::int64_t plane = std::int64_t(o.nx) * o.ny;
  std::vector<int> counts, displs;
  for (const auto& s : slabs) {
    displs.push_back(counts.empty() ? 0 : displs.back() + counts.back());
    counts.push_back(int(27 * plane * s.planes));
  }
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::vector<T> all(rank == 0 ? std::size_t(displs.back() + counts.back()) : 0);
  MPI_Gatherv(mine.data(), int(mine.size()), mpiType<T>(), all.data(), counts.data(), displs.data(), mpiType<T>(), 0,
              comm);
  r.verified = true;
  if (rank != 0) return;
  const kernels::Box box{o.nx, o.ny, o.nz};
  kernels::UniformLattice<T, Exec> ref(box, kernels::FaceSet{}, kernels::collisionFromName(o.collision));
  initTaylorGreen<T>(ref.state(), box, 0, o);
  kernels::CollisionParams<T> p;
  p.omega = T(1.0 / o.tau);
  for (int s = 0; s < o.steps; ++s) ref.step(p);
  ref.fence();
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, ref.state().storage);
  const T* refBase = h.data() + kernels::PdfField<T, Mem>::guard;
  for (std::size_t k = 0; k < slabs.size(); ++k) {
    const std::int64_t own = plane * slabs[k].planes;
    for (int n = 0; n < 27; ++n)
      for (std::int64_t i = 0; i < own; ++i) {
        const T a = all[std::size_t(displs[k] + n * own + i)];
        const T b = refBase[std::size_t(n) * ref.state().stride + std::size_t(slabs[k].first * plane + i)];
        ++r.compared;
        if (std::memcmp(&a, &b, sizeof(T)) != 0) {
          ++r.mismatches;
          r.maxAbsDiff = std::max(r.maxAbsDiff, std::abs(double(a) - double(b)));
        }
      }
  }
}

/// Timed steps: wall time of the slowest rank, exchange and wait time per step.
template <class T>
void bench(MPI_Comm comm, SlabLattice<T, Exec>& lat, const kernels::CollisionParams<T>& p,
           const MpiTaylorGreenOptions& o, MpiTaylorGreenReport& r) {
  for (int s = 0; s < o.warmup; ++s) lat.step(p);
  lat.resetTimes();
  MPI_Barrier(comm);
  const double t0 = MPI_Wtime();
  for (int s = 0; s < o.steps; ++s) lat.step(p);
  const double wall = MPI_Wtime() - t0;
  const SlabTimes& t = lat.times();
  const double mine[8] = {wall, t.exchange(), t.wait, t.pack, t.interior, t.unpack, t.boundary, 0.0};
  double slowest[8];
  MPI_Allreduce(mine, slowest, 8, MPI_DOUBLE, MPI_MAX, comm);
  r.wall_s = slowest[0];
  r.exchange_s = slowest[1] / o.steps;
  r.wait_s = slowest[2] / o.steps;
  r.phases = {slowest[3] / o.steps, slowest[4] / o.steps, slowest[2] / o.steps, slowest[5] / o.steps,
              slowest[6] / o.steps, 1};
  r.mlups = double(r.cells) * o.steps / r.wall_s / 1e6;
}

template <class T>
MpiTaylorGreenReport run(MPI_Comm comm, const MpiTaylorGreenOptions& o) {
  MpiTaylorGreenReport r;
  MPI_Comm_size(comm, &r.ranks);
  r.threads = Exec::concurrency();
  const kernels::Box box{o.nx, o.ny, o.nz};
  r.cells = box.cells();
  r.slabs = costBalancedSlabs(uniformPlaneCost(o.nz, o.nx, o.ny), r.ranks);
  SlabLattice<T, Exec> lat(comm, box, kernels::collisionFromName(o.collision), r.slabs);
  initTaylorGreen<T>(lat.state(), box, lat.slab().first - 1, o);
  kernels::CollisionParams<T> p;
  p.omega = T(1.0 / o.tau);
  std::int64_t bytes = lat.haloBytesSentPerStep();
  MPI_Allreduce(MPI_IN_PLACE, &bytes, 1, MPI_INT64_T, MPI_SUM, comm);
  r.haloBytesPerStep = bytes;
  if (o.verify) {
    for (int s = 0; s < o.steps; ++s) lat.step(p);
    verifyAgainstOneProcess(comm, lat, r.slabs, o, r);
  } else {
    bench(comm, lat, p, o, r);
  }
  return r;
}

}  // namespace

MpiTaylorGreenReport runMpiTaylorGreen(MPI_Comm comm, const MpiTaylorGreenOptions& o) {
  if (o.nx < 1 || o.ny < 1 || o.nz < 1 || o.steps < 1)
    throw std::invalid_argument("box sides and steps must be at least 1");
  (void)kernels::collisionFromName(o.collision);
  if (o.precision == "float") return run<float>(comm, o);
  if (o.precision == "double") return run<double>(comm, o);
  throw std::invalid_argument("--precision " + o.precision + ": give float or double");
}

std::string reportText(const MpiTaylorGreenOptions& o, const MpiTaylorGreenReport& r) {
  std::string s = fmt::format("decomposed Taylor-Green {}x{}x{} ({}, {}), {} ranks x {} threads, z slabs:\n", o.nx,
                              o.ny, o.nz, o.collision, o.precision, r.ranks, r.threads);
  s += describeSlabs(r.slabs);
  s += fmt::format("  halo: {} bytes sent per step (all ranks), {} per rank\n", r.haloBytesPerStep,
                   r.haloBytesPerStep / r.ranks);
  if (r.verified)
    return s + fmt::format("  after {} steps vs one process: {} of {} populations differ (max |diff| {:.3g}){}\n",
                           o.steps, r.mismatches, r.compared, r.maxAbsDiff,
                           r.mismatches == 0 ? ": bit-identical" : "");
  const auto& ph = r.phases;
  return s + fmt::format("  {} steps: {:.3f} s, {:.1f} MLUPS; exchange {:.3f} ms per step (exposed wait {:.3f} ms)\n"
                         "  per step (slowest rank): pack {:.3f} ms, interior {:.3f} ms, wait {:.3f} ms, unpack "
                         "{:.3f} ms, boundary planes {:.3f} ms\n",
                         o.steps, r.wall_s, r.mlups, 1e3 * r.exchange_s, 1e3 * r.wait_s, 1e3 * ph.pack,
                         1e3 * ph.interior, 1e3 * ph.wait, 1e3 * ph.unpack, 1e3 * ph.boundary);
}

}  // namespace wingbeat::parallel
