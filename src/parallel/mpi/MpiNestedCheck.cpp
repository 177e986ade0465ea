#include "src/parallel/mpi/MpiNestedCheck.hpp"
#include <fmt/format.h>
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include "src/parallel/mpi/SlabHierarchyFlow.hpp"

namespace wingbeat::parallel {

namespace {

using kernels::refinement::HierarchySpec;

/// The walled box with `levels` levels nested around its centre (header); every level two
/// parent cells inside its parent across the split axis, four along it; the long axis is the
/// split axis (z, or y with the roles of y and z swapped).
HierarchySpec checkSpec(const MpiNestedOptions& o) {
  if (o.levels < 2 || o.levels > 3) throw std::invalid_argument("nested check: --levels must be 2 or 3");
  if (o.axis != 1 && o.axis != 2) throw std::invalid_argument("nested check: --axis must be y or z");
  HierarchySpec s;
  s.levels.resize(std::size_t(o.levels));
  s.levels[0].n[0] = s.levels[0].n[1] = 12;
  s.levels[0].n[2] = o.nz;
  for (int l = 1; l < o.levels; ++l) {
    const auto& p = s.levels[std::size_t(l - 1)];
    auto& b = s.levels[std::size_t(l)];
    for (int a = 0; a < 2; ++a) b.origin[a] = 3, b.n[a] = 2 * (p.n[a] - 6);
    b.origin[2] = 4;
    b.n[2] = 2 * (p.n[2] - 8);
    if (b.n[2] < 2) throw std::invalid_argument("nested check: --nz too small for the levels");
  }
  for (auto& k : s.faces.kind) k = kernels::FaceKind::Wall;
  s.tau0 = 0.8;
  for (auto& b : s.levels) {
    std::swap(b.n[o.axis], b.n[2]);
    std::swap(b.origin[o.axis], b.origin[2]);
  }
  return s;
}

/// The flow of the header at level-0 position pos.
auto initialField(const MpiNestedOptions& o) {
  // in the box's own axes (x, across, along the split axis), mapped to x, y, z
  return [U = o.u0, nz = double(o.nz), a = o.axis](const double* pos, double& rho, double* u, double*) {
    int m[3] = {0, 1, 2};
    std::swap(m[a], m[2]);
    const double p[3] = {pos[m[0]], pos[m[1]], pos[m[2]]};
    const double k = 2 * M_PI / 12.0, sz = std::sin(M_PI * (p[2] + 0.5) / nz);
    rho = 1.0 + 0.01 * std::cos(k * p[0]) * sz;
    u[m[0]] = U * std::sin(k * p[0]) * std::cos(k * p[1]) * sz;
    u[m[1]] = -U * std::cos(k * p[0]) * std::sin(k * p[1]) * sz;
    u[m[2]] = 0.5 * U * std::sin(k * p[0]) * sz;
  };
}

template <class T>
MpiNestedReport runAs(MPI_Comm comm, const MpiNestedOptions& o) {
  const auto spec = checkSpec(o);
  SlabHierarchyFlow<T> split(comm, spec, Eigen::Vector3d::Zero(), 1.0, 1.0, 1.0, {}, {}, o.axis);
  kernels::refinement::GridHierarchy<T> whole(spec);
  split.initialise(initialField(o));
  whole.initialise(initialField(o));
  for (int k = 0; k < o.steps; ++k) {
    split.hierarchy().step();
    whole.step();
  }
  split.hierarchy().fence();
  whole.fence();
  MpiNestedReport r;
  for (int l = 0; l < whole.levels(); ++l) {
    auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, split.hierarchy().state(l).f);
    auto b = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, whole.state(l).f);
    const auto& lb = split.hierarchy().block(l);
    const auto& gb = whole.block(l);
    const auto own = split.ownedBlockPlanes(l);
    const int d = split.blockOffset(l), ax = o.axis;
    // a finer level's outermost ghost planes hold the wrapped pull of its last step until the
    // next explosion overwrites them: no state, not compared
    const int lext[3] = {lb.nx, lb.ny, lb.nz}, gext[3] = {gb.nx, gb.ny, gb.nz};
    const int skip = l > 0 ? 1 : 0, along = gext[ax], u = ax == 0 ? 1 : 0, v = ax == 2 ? 1 : 2;
    for (int c = std::max(own.first, skip - d); c < std::min(own.second, along - skip - d); ++c)
      for (int q = 0; q < lext[v]; ++q)
        for (int p = 0; p < lext[u]; ++p)
          for (int n = 0; n < 27; ++n) {
            int at[3];
            at[ax] = c, at[u] = p, at[v] = q;
            const T va = a(lb.index(at[0], at[1], at[2]), n);
            at[ax] += d;
            const T vb = b(gb.index(at[0], at[1], at[2]), n);
            ++r.compared;
            if (std::memcmp(&va, &vb, sizeof(T)) != 0) ++r.mismatches;
            r.maxAbsDiff = std::max(r.maxAbsDiff, std::abs(double(va) - double(vb)));
          }
    r.expected += 27 * std::int64_t(gext[u]) * gext[v] * (along - 2 * skip);
  }
  MPI_Allreduce(MPI_IN_PLACE, &r.compared, 1, MPI_INT64_T, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &r.mismatches, 1, MPI_INT64_T, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &r.maxAbsDiff, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Comm_size(comm, &r.ranks);
  r.slabs = nestedSlabs(spec, r.ranks, o.axis);
  return r;
}

}  // namespace

MpiNestedReport runMpiNestedCheck(MPI_Comm comm, const MpiNestedOptions& o) {
  if (o.precision == "double") return runAs<double>(comm, o);
  if (o.precision == "float") return runAs<float>(comm, o);
  throw std::invalid_argument("nested check: --precision must be float or double");
}

std::string reportText(const MpiNestedOptions& o, const MpiNestedReport& r) {
  const std::string box = o.axis == 1 ? fmt::format("12 x {} x 12", o.nz) : fmt::format("12 x 12 x {}", o.nz);
  std::string s = fmt::format("nested hierarchy, {} levels, level 0 {}, {} level-0 steps, {}, {} ranks, {} slabs\n",
                              o.levels, box, o.steps, o.precision, r.ranks, "xyz"[o.axis]);
  s += describeSlabs(r.slabs);
  s += fmt::format("compared {} populations of {} ({}), {} not bit-identical, largest |difference| {:.3g}\n",
                   r.compared, r.expected, r.compared == r.expected ? "every one once" : "NOT every one once",
                   r.mismatches, r.maxAbsDiff);
  return s;
}

}  // namespace wingbeat::parallel
