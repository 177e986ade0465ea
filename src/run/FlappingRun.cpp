// Implements: src/run/FlappingRun.hpp. The run is a pipeline of small steps:
//   planRun        everything decided from the case (planform, pitch set-up, grid, memory,
//                  time estimate) and every refusal, before the output folder is touched;
//   RunDirectory   lock, old-output and temporaries handling (src/run/RunDirectory.hpp);
//   build*Flow     the aerodynamic backend and its step hooks (allocates);
//   march          the coupled steps, with stop signals, divergence checks and periodic
//                  republishing of the outputs;
//   buildSummary / publishOutputs   summary.json and timeseries.csv;
//   printResults   the headline lines.
// On several MPI ranks (src/run/RankedRun.hpp) the same pipeline runs on every rank with the
// uniform grid split into z slabs; rank 0 writes the outputs.
#include "src/run/FlappingRun.hpp"
#include <Kokkos_Core.hpp>
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include "coupling/CycleAverages.hpp"
#include "coupling/FreePitch.hpp"
#include "coupling/FsiDriver.hpp"
#include "coupling/aero/QuasiSteadyBackend.hpp"
#include "output/AtomicFile.hpp"
#include "output/FlowSnapshotWriter.hpp"
#include "output/SnapshotSchedule.hpp"
#include "src/flow/layout/FlappingGrid.hpp"
#include "src/flow/layout/FlappingHierarchy.hpp"
#include "src/flow/FlowFields.hpp"
#include "src/flow/NestedBodyFlow.hpp"
#include "src/flow/LbmWingBackend.hpp"
#include "src/cli/PlotCommand.hpp"
#include "src/flow/PhaseTiming.hpp"
#include "src/run/FlappingSetup.hpp"
#include "src/run/FlowDivergence.hpp"
#include "src/run/MemoryEstimate.hpp"
#include "src/run/RunDirectory.hpp"
#include "src/run/RunCheckpoint.hpp"
#include "src/run/RunOutputs.hpp"
#include "src/run/StopSignal.hpp"
#include "src/run/RankedRun.hpp"
#include "src/parallel/Ranks.hpp"
#include "src/parallel/HierarchySlices.hpp"
#include "src/parallel/SlabSplit.hpp"
#include "src/parallel/VtkRanks.hpp"
#if defined(WINGBEAT_HAVE_MPI)
#include <mpi.h>
#include "src/parallel/mpi/SlabBodyFlow.hpp"
#include "src/parallel/mpi/SlabHierarchyFlow.hpp"
#endif

namespace wingbeat {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;
/// Nominal speeds for the run-time estimate: LBM cell updates per second and thread (D3Q27
/// cumulant, float, one CPU core), quasi-steady strip evaluations per second.
constexpr double kNominalMlupsPerThread = 10.0, kNominalStripsPerSecond = 2e7;

double wallSince(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

/// One progress line (terminal: rewritten in place; otherwise a log line every ~10 %).
class Progress {
 public:
  Progress(bool quiet, long total, double period_s) : quiet_(quiet), tty_(isatty(fileno(stdout))), total_(total), T_(period_s) {}
  void update(long step, double t_s, double theta_rad, double lift_N, double wall_s, double mlups) {
    if (quiet_) return;
    const double frac = double(step) / std::max(1L, total_);
    const bool due = tty_ ? wall_s - last_ >= 0.5 : frac >= nextFrac_;
    if (!due && step != total_) return;
    last_ = wall_s;
    while (nextFrac_ <= frac) nextFrac_ += 0.1;
    const double eta = frac > 0 ? wall_s * (1 - frac) / frac : 0;
    const std::string line =
        fmt::format("t = {:7.3f} ms  period {:.2f}  {:5.1f} %  ETA {:6.0f} s{}  theta {:+6.1f} deg  F_L {:+8.1f} uN",
                    t_s * 1e3, t_s / T_, 100 * frac, eta, mlups > 0 ? fmt::format("  {:6.1f} MLUPS", mlups) : "",
                    theta_rad / kDeg, lift_N * 1e6);
    if (tty_) fmt::print("\r{}", line);
    else fmt::print("  {}\n", line);
    std::fflush(stdout);
  }
  void done() {
    if (!quiet_ && tty_) fmt::print("\n");
  }

 private:
  bool quiet_, tty_;
  long total_;
  double T_, last_ = -1e9, nextFrac_ = 0.1;
};

FlappingGridOptions gridOptions(const FlappingCase& c) {
  FlappingGridOptions go;
  go.cellsPerChord = c.cellsPerChord;
  go.maxLatticeSpeed = c.maxLatticeSpeed;
  go.marginChords = c.marginChords;
  go.spongeChords = c.spongeChords;
  go.spongeStrength = c.spongeStrength;
  return go;
}

/// Everything decided from the case alone, before the output folder is touched.
struct Plan {
  explicit Plan(geometry::Planform p) : planform(std::move(p)) {}
  geometry::Planform planform;
  geometry::PlanformProperties pp;
  double T = 0, phiDotMax = 0, Re = 0;
  coupling::FsiSetup s;
  std::optional<FlappingGrid> uniform;
  std::optional<FlappingHierarchy> nested;
  MemoryEstimate memory;
  double cellUpdatesPerStep = 0;  ///< LBM cell updates per (finest) time step, estimated
  long totalSteps = 0, stepsPerPeriod = 0;
  fs::path dir;     ///< this rank's folder (src/run/RankedRun.hpp, rankDirectory)
  fs::path vtkDir;  ///< the flow snapshots, one folder for all ranks
};

/// The grid's units, with a refusal that names the keys (tau - 1/2 is proportional to
/// cells_per_chord x max_lattice_speed at a given viscosity and tip speed).
template <class F>
auto gridOrRefuse(const FlappingCase& c, F make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    std::string why = e.what();
    why = why.substr(0, why.find("; refine dt"));  // the generic advice names no key
    if (why.find("tau") != std::string::npos)
      throw CaseError(fmt::format(
          "{}: {}.\n  tau - 1/2 grows in proportion to lbm.cells_per_chord (now {}) and to lbm.max_lattice_speed "
          "(now {}); raise one of them (or fluid.kinematic_viscosity = {} m^2/s, if that was meant). A smaller "
          "lbm.max_lattice_speed or fewer cells per chord lower tau further",
          c.sourcePath, why, c.cellsPerChord, c.maxLatticeSpeed, c.viscosity_m2s));
    throw CaseError(fmt::format("{}: {} (keys lbm.cells_per_chord = {}, lbm.max_lattice_speed = {})", c.sourcePath, why,
                                c.cellsPerChord, c.maxLatticeSpeed));
  }
}

int valueBytes(const FlappingCase& c) { return c.precision == Precision::Double ? 8 : 4; }

/// Boundary links near the wing and the output buffers (MemoryEstimate.hpp).
void addRunBuffers(MemoryEstimate& m, const FlappingCase& c, const Plan& p, double dx_m, double snapshotCells) {
  const double wettedFaces = 2 * p.pp.area_m2 / (dx_m * dx_m);
  m.items.push_back({"wing boundary links", wettedFaces * 64 * 48});
  if (c.vtkEveryPeriods > 0 || !c.vtkPhases.empty())
    m.items.push_back({"flow snapshot buffers", snapshotCells / std::pow(double(c.vtkStride), 3) * 96});
  const double rows = double(c.periods) * std::min<double>(c.rowsPerPeriod, double(p.stepsPerPeriod));
  m.items.push_back({"time series", rows * (timeSeriesColumns().size() + 8) * 8 * 2});
}

void planUniform(const FlappingCase& c, Plan& p) {
  p.uniform = gridOrRefuse(c, [&] {
    // makeFlappingGrid takes the amplitude of a sinusoid: Phi0 2 pi f = peak phiDot
    return makeFlappingGrid(p.planform, c.frequency_Hz, p.phiDotMax / (2 * M_PI * c.frequency_Hz), c.viscosity_m2s,
                            c.density_kgm3, gridOptions(c));
  });
  p.s.dt_s = p.uniform->frame.dt_s;
  const double cells = double(p.uniform->frame.box.cells());
  p.cellUpdatesPerStep = cells;
  addLatticeLevel(p.memory, "", cells, valueBytes(c));
  p.memory.items.push_back({"sponge lists", cells * 0.5 * (4 + valueBytes(c))});
}

void planNested(const FlappingCase& c, Plan& p) {
  p.nested = gridOrRefuse(c, [&] {
    return makeFlappingHierarchy(p.planform, c.frequency_Hz, p.phiDotMax / (2 * M_PI * c.frequency_Hz),
                                 c.viscosity_m2s, c.density_kgm3, gridOptions(c), c.levels, c.levelMarginCells);
  });
  auto& g = *p.nested;
  g.spec.collision = c.collision;
  g.spec.interface = c.interface;
  g.spec.tau0 = 0.5 + std::ldexp(g.units.tau() - 0.5, -(c.levels - 1));
  p.s.dt_s = g.units.dt_s;
  double updatesPerCoarse = 0;
  for (int l = 0; l < int(g.spec.levels.size()); ++l) {
    const auto& n = g.spec.levels[l].n;
    const int pad = l == 0 ? 0 : kernels::refinement::Nest::ghost;
    const double block = double(n[0] + 2 * pad) * double(n[1] + 2 * pad) * double(n[2] + 2 * pad);
    addLatticeLevel(p.memory, fmt::format("level {}", l), block, valueBytes(c));
    updatesPerCoarse += double(kernels::refinement::GridHierarchy<float>::countsOf(g.spec, l).updatesPerCoarseStep);
    if (l == 0) p.memory.items.push_back({"sponge lists", block * 0.5 * (4 + valueBytes(c))});
  }
  p.cellUpdatesPerStep = updatesPerCoarse / std::ldexp(1.0, c.levels - 1);
}

/// A warning when the run is estimated to take more than an hour at the nominal speeds.
void warnLongRun(const FlappingCase& c, const Plan& p, int threads) {
  double seconds;
  std::string basis;
  if (c.backend == Backend::QuasiSteady) {
    seconds = double(p.totalSteps) * c.strips * 3 / kNominalStripsPerSecond;
    basis = fmt::format("{} steps x {} strips at a nominal {:.0e} strip evaluations/s", p.totalSteps, c.strips,
                        kNominalStripsPerSecond);
  } else {
    const double mlups = kNominalMlupsPerThread * std::max(1, threads);
    seconds = p.cellUpdatesPerStep * double(p.totalSteps) / (mlups * 1e6);
    basis = fmt::format("{:.3g} cell updates at a nominal {:.0f} MLUPS ({} threads)",
                        p.cellUpdatesPerStep * double(p.totalSteps), mlups, threads);
  }
  if (seconds > 3600)
    fmt::print(stderr, "warning: this run is estimated to take {:.1f} h ({}); fewer case.periods, steps or cells "
               "shorten it\n", seconds / 3600, basis);
}

Plan planRun(const FlappingCase& c, const RunOptions& opt) {
  checkPlainName(c.name, c.sourcePath);
  Plan p(loadCasePlanform(c));
  p.pp = p.planform.properties();
  p.T = 1.0 / c.frequency_Hz;
  p.s = buildFsiSetup(c, p.pp);
  p.phiDotMax = peakFlappingRate(*p.s.flapping, p.T);
  if (p.phiDotMax == 0 && p.s.hinge)  // phi = 0, free pitch decay: the pitch sets the speed scale
    p.phiDotMax = coupling::freePitchEdgeSpeed_m_s(p.s.theta0_rad, p.s.hinge->stiffness_Nm_per_rad(p.s.theta0_rad, 0),
                                                   c.Jy_kgm2, p.pp.maxChord_m) / p.pp.span_m;
  if (c.backend == Backend::Lbm && !(p.phiDotMax * p.pp.span_m > 0))
    throw CaseError(fmt::format("{}: key 'kinematics.phi_amplitude_deg' (or the phi series): the peak tip speed is 0, "
                                "and the wing starts at rest (kinematics.theta_initial_deg = 0), so the LBM has no velocity "
                                "scale for its time step; give a flapping amplitude > 0 or an initial pitch angle",
                                c.sourcePath));
  if (c.backend == Backend::QuasiSteady) p.s.dt_s = p.T / c.stepsPerPeriod;
  else if (c.levels > 1) planNested(c, p);
  else planUniform(c, p);
  p.stepsPerPeriod = std::lround(p.T / p.s.dt_s);
  p.totalSteps = p.stepsPerPeriod * c.periods;
  // rows at whole-period boundaries: the row interval divides the steps per period
  p.s.recordEvery = std::max(1, int(p.stepsPerPeriod / c.rowsPerPeriod));
  while (p.stepsPerPeriod % p.s.recordEvery != 0) --p.s.recordEvery;
  const double dx = p.uniform ? p.uniform->frame.dx_m : p.nested ? p.nested->units.dx_m : p.pp.meanChord_m;
  addRunBuffers(p.memory, c, p, dx, p.cellUpdatesPerStep);
  refuseBeyondAvailable(p.memory, availableMemoryBytes(), c.sourcePath,
                        "fewer lbm.cells_per_chord, a smaller lbm.margin_chords, more lbm.levels, a larger "
                        "output.vtk_stride, or lbm.precision = \"float\" reduce it");
  warnLongRun(c, p, opt.threads);
  p.Re = 2 * (2 * p.phiDotMax / (2 * M_PI * c.frequency_Hz)) * c.frequency_Hz * p.pp.r2hat * p.pp.span_m *
         p.pp.meanChord_m / c.viscosity_m2s;
  p.dir = opt.outDir.empty() ? fs::path("runs") / c.name : fs::path(opt.outDir);
  if (!opt.restartDir.empty()) {
    if (!opt.outDir.empty() && fs::path(opt.outDir).lexically_normal() != fs::path(opt.restartDir).lexically_normal())
      throw CaseError(fmt::format("--restart {} continues the run in that folder; drop --out {}", opt.restartDir,
                                  opt.outDir));
    p.dir = opt.restartDir;
  }
  refuseOnRanks(c, opt.ranks > 0 ? opt.ranks : parallel::worldSize(), p.uniform ? p.uniform->frame.box.nz : 0,
                p.nested ? &p.nested->spec : nullptr);
  p.vtkDir = p.dir / "vtk";
  p.dir = rankDirectory(p.dir);
  return p;
}

/// The aerodynamic backend and its per-step hooks.
struct Flow {
  std::shared_ptr<coupling::AerodynamicBackend> backend;
  std::function<void()> advance;                                   ///< null: quasi-steady
  std::function<void(double, const coupling::WingState&)> snapshot;  ///< null: no flow fields
  std::function<bool()> snapshotReady;  ///< nested grids: all levels at one time (null: always)
  std::function<std::optional<DivergenceHit>()> divergence;          ///< null: nothing to scan
  nlohmann::json grid = nlohmann::json::object();
  double cells = 0;  ///< cell updates per (finest) step
  std::function<void(CheckpointWriter&)> save;  ///< the flow's state (null: quasi-steady)
  std::function<void(CheckpointReader&)> load;
  /// Several ranks: the stop signal all ranks act on (collective; null: one process).
  std::function<int(int)> agreeOnStop;
  /// Several ranks: this rank's decomposition figures for summary.json (null: one process).
  std::function<nlohmann::json(long steps)> rankReport;
};

/// The hooks every LBM backend gives the driver: the flow step, the checkpoint and the backend.
template <class Backend>
void bindLbmBackend(Flow& f, const std::shared_ptr<Backend>& b) {
  f.backend = b;
  f.advance = [b] { b->advance(); };
  f.save = [b](CheckpointWriter& w) { b->checkpoint(w); };
  f.load = [b](CheckpointReader& r) { b->checkpoint(r); };
}

/// What a checkpoint must match to continue this run (src/run/RunCheckpoint.hpp).
CheckpointIdentity checkpointIdentity(const FlappingCase& c, const Plan& p) {
  CheckpointIdentity id;
  id.caseToml = restartInvariantToml(c);
  id.build = buildId();
  id.totalSteps = p.totalSteps;
  if (p.uniform) id.grid.push_back({p.uniform->frame.box.nx, p.uniform->frame.box.ny, p.uniform->frame.box.nz});
  if (p.nested)
    for (const auto& l : p.nested->spec.levels) id.grid.push_back({l.n[0], l.n[1], l.n[2]});
  if (!id.grid.empty()) id.precision = caseName(c.precision);
  if (parallel::worldSize() > 1)  // each rank continues from its own slab's checkpoint
    id.build += fmt::format(", rank {} of {}", parallel::worldRank(), parallel::worldSize());
  return id;
}

nlohmann::json uniformGridJson(const FlappingCase& c, const Plan& p) {
  const auto& g = *p.uniform;
  const auto& bx = g.frame.box;
  const double peakTip = p.phiDotMax * p.pp.span_m;
  return {{"levels", 1},
          {"cells", {bx.nx, bx.ny, bx.nz}},
          {"cell_count", bx.cells()},
          {"dx_m", g.frame.dx_m},
          {"dt_s", g.frame.dt_s},
          {"steps_per_period", p.stepsPerPeriod},
          {"cells_per_mean_chord", p.pp.meanChord_m / g.frame.dx_m},
          {"tau", g.units.tau()},
          {"lattice_tip_speed", peakTip * g.frame.dt_s / g.frame.dx_m},
          {"mach_tip", peakTip * g.frame.dt_s / g.frame.dx_m * std::sqrt(3.0)},
          {"sponge_cells", g.sponge.cells},
          {"far_field", "equilibrium at rest behind the absorbing layer"},
          {"collision", caseName(c.collision)},
          {"precision", caseName(c.precision)},
          {"bytes", double(bx.cells()) * 2 * 27 * valueBytes(c)},
          {"bytes_estimate", p.memory.total()}};
}

void printUniformGrid(const Plan& p, const nlohmann::json& j) {
  const auto& g = *p.uniform;
  const auto& bx = g.frame.box;
  fmt::print("LBM grid: {} x {} x {} = {:.2f} M cells ({:.0f} MB), dx = {:.4g} mm (c̄/dx = {:.1f}), dt = {:.4g} us "
             "({} steps/period), tau = {:.6f}, tip Ma = {:.3f}, sponge {} cells\n",
             bx.nx, bx.ny, bx.nz, bx.cells() / 1e6, j["bytes"].get<double>() / 1e6, g.frame.dx_m * 1e3,
             p.pp.meanChord_m / g.frame.dx_m, g.frame.dt_s * 1e6, p.stepsPerPeriod, g.units.tau(),
             j["mach_tip"].get<double>(), g.sponge.cells);
}

/// The wing's surface for a snapshot: the planform in the pose of the state (rotation point O).
output::WingSurface wingSurfaceAt(const geometry::Planform& planform, const coupling::WingState& st,
                                  const Eigen::Vector3d& o) {
  return output::WingSurface::fromPlanform(planform, geometry::Pose::fromEulerZYX(st.phi_rad, st.theta_rad, 0.0, o));
}

/// The plate's edge smearing and swept-load spreading the case asks for.
PlateTreatment plateTreatment(const FlappingCase& c) { return {c.plateEdgeBlend_cells, c.sweptSpreadSteps}; }

#if defined(WINGBEAT_HAVE_MPI)
/// The rank's divergence scan, combined over the ranks: the hit of the lowest rank that has one,
/// on every rank; offset(level) moves its cell index along the cut axis `axis` to the whole
/// block's planes. Collective.
template <class Offset>
std::optional<DivergenceHit> agreedHit(std::optional<DivergenceHit> hit, int axis, const Offset& offset) {
  struct {
    double found;
    int rank;
  } in{hit ? 1.0 : 0.0, parallel::worldRank()}, out{};  // MAXLOC: ties go to the lowest rank
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, MPI_COMM_WORLD);
  if (out.found == 0) return std::nullopt;
  DivergenceHit h = hit ? *hit : DivergenceHit{};
  if (hit) h.cell[axis] += offset(h.level);
  MPI_Bcast(&h, int(sizeof h), MPI_BYTE, out.rank, MPI_COMM_WORLD);
  return h;
}

/// The uniform grid split into z slabs over the ranks (src/parallel/mpi/SlabBodyFlow.hpp); a
/// flow snapshot is written in pieces, one per rank.
template <class TT>
void setupSlabs(const FlappingCase& c, Plan& p, Flow& f, output::FlowSnapshotWriter* vtk) {
  using FlowT = parallel::SlabBodyFlow<TT>;
  const auto& g = *p.uniform;
  auto b = std::make_shared<LbmWingBackend<TT, FlowT>>(p.planform, g.rotationPoint_m, [&](BodySpec wing) {
    return std::make_unique<FlowT>(MPI_COMM_WORLD, g.frame, g.faces, c.collision, g.units.tau(), c.density_kgm3,
                                   std::vector<BodySpec>{std::move(wing)}, plateTreatment(c), slabGranule(c));
  });
  b->flow().setSponge(g.sponge);
  bindLbmBackend(f, b);
  f.divergence = [b, o = g.rotationPoint_m, tau = g.units.tau(), lim = c.maxLatticeSpeed] {
    auto& flow = b->flow();
    flow.refreshGhosts();  // the ghosts hold a wrapped update until the next exchange
    return agreedHit(scanUniformLattice<TT>(flow.lattice(), flow.frame(), o, tau, lim), 2,
                     [z = flow.placement().offset()](int) { return z; });
  };
  if (vtk)
    f.snapshot = [b, g, vtk, &p](double t, const coupling::WingState& st) {
      const auto piece = b->flow().snapshotPiece(g.units, vtk->options().sampling);
      vtk->writePieces(t, piece ? std::vector<output::ImageLevel>{*piece} : std::vector<output::ImageLevel>{},
                       wingSurfaceAt(p.planform, st, g.rotationPoint_m));
    };
  f.agreeOnStop = agreedStopSignal;
  f.rankReport = [b](long steps) {
    const auto& flow = b->flow();
    return nlohmann::json{{"halo_bytes_sent_last_step", flow.haloBytesSentLastStep()},
                          {"halo_bytes_sent_per_step", steps > 0 ? double(flow.haloBytesSent()) / double(steps) : 0.0}};
  };
}
#endif

template <class TT>
void setupUniform(const FlappingCase& c, Plan& p, Flow& f, output::FlowSnapshotWriter* vtk) {
#if defined(WINGBEAT_HAVE_MPI)
  if (parallel::worldSize() > 1) return setupSlabs<TT>(c, p, f, vtk);
#endif
  const auto& g = *p.uniform;
  auto b = std::make_shared<LbmWingBackend<TT>>(p.planform, g.frame, g.faces, c.collision, g.units.tau(),
                                                c.density_kgm3, g.rotationPoint_m, plateTreatment(c));
  b->flow().setSponge(g.sponge);
  bindLbmBackend(f, b);
  f.divergence = [b, frame = g.frame, o = g.rotationPoint_m, tau = g.units.tau(), lim = c.maxLatticeSpeed] {
    return scanUniformLattice<TT>(b->flow().lattice(), frame, o, tau, lim);
  };
  if (vtk)
    f.snapshot = [b, g, vtk, &p](double t, const coupling::WingState& st) {
      auto levels = flowSnapshot<TT>(b->flow().lattice().space(), b->flow().lattice().state(), g.frame, g.units,
                                     vtk->options().sampling);
      vtk->write(t, levels, wingSurfaceAt(p.planform, st, g.rotationPoint_m));
    };
}

/// Several ranks: the z slabs of the uniform grid or the slabs of level 0 of the nested grids
/// along their cut axis (planes and shares of the cost), in the grid's JSON and on the terminal.
void addSlabs(const FlappingCase& c, const Plan& p, nlohmann::json& grid, bool quiet) {
  if (parallel::worldSize() == 1) return;
  parallel::NestedCut cut;
  if (p.uniform) {
    const auto& b = p.uniform->frame.box;
    cut.slabs = parallel::costBalancedSlabs(parallel::uniformPlaneCost(b.nz, b.nx, b.ny), parallel::worldSize(),
                                            slabGranule(c));
  } else {
    cut = parallel::nestedCut(p.nested->spec, parallel::worldSize(), nestedCutAxis(c), slabGranule(c));
  }
  const char axis = "xyz"[cut.axis];
  grid["ranks"] = parallel::worldSize();
  grid["slab_axis"] = std::string(1, axis);
  for (const auto& s : cut.slabs) grid["slab_planes"].push_back(s.planes);
  if (!quiet) fmt::print("{} ranks, {} slabs:\n{}", parallel::worldSize(), axis, parallel::describeSlabs(cut.slabs));
}

Flow buildUniformFlow(const FlappingCase& c, Plan& p, output::FlowSnapshotWriter* vtk, bool quiet) {
  Flow f;
  if (c.precision == Precision::Double) setupUniform<double>(c, p, f, vtk);
  else setupUniform<float>(c, p, f, vtk);
  f.cells = p.cellUpdatesPerStep;
  f.grid = uniformGridJson(c, p);
  if (!quiet) printUniformGrid(p, f.grid);
  addSlabs(c, p, f.grid, quiet);
  return f;
}

/// Where level 0 of the nested grids sits: origin, spacing and step.
geometry::LatticeFrame levelZeroFrame(const FlappingHierarchy& g) {
  geometry::LatticeFrame frame0;
  for (int a = 0; a < 3; ++a) frame0.origin_m[a] = g.origin0_m[a];
  frame0.dx_m = g.dx0_m;
  frame0.dt_s = g.dt0_s;
  return frame0;
}

/// The levels of the whole hierarchy in the grid's JSON (counts from the spec, bytes summed over
/// the ranks' hierarchies) and the cell updates per finest step.
template <class H>
void addNestedLevels(const H& local, const kernels::refinement::HierarchySpec& whole, double dx0_m, Flow& f) {
  nlohmann::json perLevel = nlohmann::json::array();
  double updatesPerCoarse = 0, bytes = 0;
  for (int l = 0; l < local.levels(); ++l) {
    auto st = H::countsOf(whole, l);
    st.bytes = std::int64_t(parallel::sumOverRanks(double(local.stats(l).bytes)));
    const auto& n = whole.levels[std::size_t(l)].n;
    perLevel.push_back({{"level", l}, {"cells", {n[0], n[1], n[2]}}, {"block_cells", st.blockCells},
                        {"own_cells", st.ownCells}, {"bytes", st.bytes}, {"updates_per_coarse_step", st.updatesPerCoarseStep},
                        {"dx_m", std::ldexp(dx0_m, -l)}, {"tau", st.tau}});
    updatesPerCoarse += double(st.updatesPerCoarseStep);
    bytes += double(st.bytes);
  }
  f.cells = updatesPerCoarse / std::ldexp(1.0, local.levels() - 1);  // cell updates per finest step
  f.grid = {{"per_level", perLevel}, {"bytes", bytes}, {"cell_updates_per_finest_step", f.cells}};
}

#if defined(WINGBEAT_HAVE_MPI)
/// Nested grids split into y or z slabs of every level over the ranks
/// (src/parallel/mpi/SlabHierarchyFlow.hpp); a flow snapshot is written in pieces, one per rank
/// and level.
template <class TT>
void setupNestedSlabs(const FlappingCase& c, Plan& p, Flow& f, output::FlowSnapshotWriter* vtk) {
  using FlowT = parallel::SlabHierarchyFlow<TT>;
  const auto& g = *p.nested;
  auto b = std::make_shared<LbmWingBackend<TT, FlowT>>(p.planform, g.rotationPoint_m, [&](BodySpec wing) {
    return std::make_unique<FlowT>(MPI_COMM_WORLD, g.spec, g.origin0_m, g.dx0_m, g.dt0_s, c.density_kgm3,
                                   std::vector<BodySpec>{wing}, plateTreatment(c), nestedCutAxis(c), slabGranule(c));
  });
  bindLbmBackend(f, b);
  f.divergence = [b, dx0 = g.dx0_m, o = g.rotationPoint_m, lim = c.maxLatticeSpeed] {
    auto& flow = b->flow();
    return agreedHit(scanHierarchy<TT>(flow.hierarchy(), flow.localOrigin0_m(), dx0, o, lim), flow.cutAxis(),
                     [&flow](int l) { return flow.blockOffset(l); });
  };
  if (vtk) {
    f.snapshot = [b, frame0 = levelZeroFrame(g), vtk, &p, rp = g.rotationPoint_m, rho = c.density_kgm3](
                     double t, const coupling::WingState& st) {
      vtk->writePieces(t, b->flow().snapshotPieces(frame0, rho, vtk->options().sampling),
                       wingSurfaceAt(p.planform, st, rp));
    };
    f.snapshotReady = [b] { return b->flow().levelsAligned(); };
  }
  f.agreeOnStop = agreedStopSignal;
  f.rankReport = [b](long steps) {
    return nlohmann::json{
        {"halo_bytes_sent_per_step", steps > 0 ? double(b->flow().haloBytesSent()) / double(steps) : 0.0}};
  };
  addNestedLevels(b->flow().hierarchy(), g.spec, g.dx0_m, f);
}
#endif

template <class TT>
void setupNested(const FlappingCase& c, Plan& p, Flow& f, output::FlowSnapshotWriter* vtk) {
#if defined(WINGBEAT_HAVE_MPI)
  if (parallel::worldSize() > 1) return setupNestedSlabs<TT>(c, p, f, vtk);
#endif
  using FlowT = NestedBodyFlow<TT>;
  const auto& g = *p.nested;
  auto b = std::make_shared<LbmWingBackend<TT, FlowT>>(p.planform, g.rotationPoint_m, [&](BodySpec wing) {
    return std::make_unique<FlowT>(g.spec, g.origin0_m, g.dx0_m, g.dt0_s, c.density_kgm3, std::vector<BodySpec>{wing},
                                   plateTreatment(c));
  });
  bindLbmBackend(f, b);
  f.divergence = [b, o0 = g.origin0_m, dx0 = g.dx0_m, o = g.rotationPoint_m, lim = c.maxLatticeSpeed] {
    return scanHierarchy<TT>(b->flow().hierarchy(), o0, dx0, o, lim);
  };
  if (vtk) {
    f.snapshot = [b, frame0 = levelZeroFrame(g), vtk, &p, rp = g.rotationPoint_m, rho = c.density_kgm3](double t,
                                                                                    const coupling::WingState& st) {
      auto levels = flowSnapshot<TT>(b->flow().hierarchy(), frame0, rho, vtk->options().sampling);
      vtk->write(t, levels, wingSurfaceAt(p.planform, st, rp));
    };
    // all levels at one time only between level-0 steps: a due snapshot waits for that
    f.snapshotReady = [b] { return b->flow().levelsAligned(); };
  }
  addNestedLevels(b->flow().hierarchy(), g.spec, g.dx0_m, f);
}

void nestedGridJson(const FlappingCase& c, const Plan& p, nlohmann::json& j) {
  const auto& g = *p.nested;
  const double peakTip = p.phiDotMax * p.pp.span_m;
  const auto& n0 = g.spec.levels[0].n;
  j.update({{"levels", c.levels},
            {"cells", {n0[0], n0[1], n0[2]}},
            {"cell_count", std::int64_t(j["per_level"][0]["block_cells"])},
            {"dx_m", g.units.dx_m},
            {"dt_s", g.units.dt_s},
            {"dx0_m", g.dx0_m},
            {"dt0_s", g.dt0_s},
            {"steps_per_period", p.stepsPerPeriod},
            {"cells_per_mean_chord", p.pp.meanChord_m / g.units.dx_m},
            {"tau", g.units.tau()},
            {"tau0", g.spec.tau0},
            {"lattice_tip_speed", peakTip * g.units.dt_s / g.units.dx_m},
            {"mach_tip", peakTip * g.units.dt_s / g.units.dx_m * std::sqrt(3.0)},
            {"sponge_cells", g.spec.sponge.cells},
            {"far_field", "equilibrium at rest behind the absorbing layer (level 0)"},
            {"collision", caseName(c.collision)},
            {"precision", caseName(c.precision)},
            {"bytes_estimate", p.memory.total()}});
}

void printNestedGrid(const FlappingCase& c, const Plan& p, const nlohmann::json& j) {
  const auto& g = *p.nested;
  fmt::print("LBM grid: {} levels, finest dx = {:.4g} mm (c̄/dx = {:.1f}), dt = {:.4g} us ({} finest steps/period), "
             "tau = {:.6f} (level 0: {:.6f}), tip Ma = {:.3f}, {:.0f} MB\n",
             c.levels, g.units.dx_m * 1e3, p.pp.meanChord_m / g.units.dx_m, g.units.dt_s * 1e6, p.stepsPerPeriod,
             g.units.tau(), g.spec.tau0, j["mach_tip"].get<double>(), j["bytes"].get<double>() / 1e6);
  for (const auto& L : j["per_level"])
    fmt::print("  level {}: {} x {} x {} cells, dx = {:.4g} mm, tau = {:.6f}, {:.1f} MB, {} cell updates per level-0 step\n",
               L["level"].get<int>(), L["cells"][0].get<int>(), L["cells"][1].get<int>(), L["cells"][2].get<int>(),
               L["dx_m"].get<double>() * 1e3, L["tau"].get<double>(), L["bytes"].get<double>() / 1e6,
               L["updates_per_coarse_step"].get<std::int64_t>());
}

Flow buildNestedFlow(const FlappingCase& c, Plan& p, output::FlowSnapshotWriter* vtk, bool quiet) {
  Flow f;
  if (c.precision == Precision::Double) setupNested<double>(c, p, f, vtk);
  else setupNested<float>(c, p, f, vtk);
  nestedGridJson(c, p, f.grid);
  if (!quiet) printNestedGrid(c, p, f.grid);
  addSlabs(c, p, f.grid, quiet);
  return f;
}

Flow buildFlow(const FlappingCase& c, Plan& p, output::FlowSnapshotWriter* vtk, bool quiet) {
  if (p.uniform) return buildUniformFlow(c, p, vtk, quiet);
  if (p.nested) return buildNestedFlow(c, p, vtk, quiet);
  Flow f;
  f.backend = std::make_shared<coupling::QuasiSteadyBackend>(stripsOf(p.planform, c.strips), qsParams(c));
  if (vtk && !quiet)
    fmt::print("note: output.vtk_* asks for flow fields; the quasi-steady backend has none (no vtk/ written)\n");
  return f;
}

std::unique_ptr<output::FlowSnapshotWriter> makeSnapshotWriter(const FlappingCase& c, const Plan& p,
                                                               output::SnapshotSchedule& schedule) {
  if (!(c.vtkEveryPeriods > 0 || !c.vtkPhases.empty()) || c.backend != Backend::Lbm) return nullptr;
  output::SnapshotOptions so;
  so.sampling.stride = c.vtkStride;
  so.controller = parallel::vtkController();
  schedule.period_s = p.T;
  schedule.everyPeriods = c.vtkEveryPeriods > 0 ? c.vtkEveryPeriods : 1.0;
  schedule.phases = c.vtkPhases;
  return std::make_unique<output::FlowSnapshotWriter>(p.vtkDir.string(), so);
}

void printCaseLine(const FlappingCase& c, const Plan& p, const Flow& f) {
  fmt::print("case {}: backend {}, mode {}, planform {} (S = {:.2f} mm^2, R = {:.2f} mm, c̄ = {:.3f} mm), f = {} Hz, "
             "{} periods, pitch scheme {}, dt = {:.4g} us, Re = {:.0f}\n",
             c.name, f.backend->name(), caseName(c.mode), p.planform.name(), p.pp.area_m2 * 1e6, p.pp.span_m * 1e3,
             p.pp.meanChord_m * 1e3, c.frequency_Hz, c.periods, caseName(c.scheme), p.s.dt_s * 1e6, p.Re);
  if (f.advance) fmt::print("memory (estimated before allocating):\n{}", p.memory.report());
}

/// How the step loop ended.
struct Outcome {
  std::string status = "finished";  ///< finished | diverged | interrupted | failed | stopped
  std::string failure;
  int signal = 0;
  double loopWall_s = 0, mlups = 0;
  nlohmann::json checkpoint;  ///< the last checkpoint written (path, step, bytes, seconds)
};

/// The summary.json object: metadata, grid, and the cycle averages of the finished periods
/// (all of them for a finished run; those done so far while running or after a stop).
nlohmann::json buildSummary(const FlappingCase& c, const Plan& p, const Flow& f, const coupling::TimeSeries& ts,
                            const Outcome& o, double wall_s, const output::FlowSnapshotWriter* vtk) {
  nlohmann::json j;
  j["case"] = c.name;
  j["status"] = o.status;
  j["backend"] = caseName(c.backend);
  j["backend_description"] = f.backend->name();
  j["mode"] = caseName(c.mode);
  j["planform"] = p.planform.name();
  j["frequency_Hz"] = c.frequency_Hz;
  j["periods"] = c.periods;
  j["pitch_scheme"] = caseName(c.scheme);
  j["dt_s"] = p.s.dt_s;
  j["reynolds"] = p.Re;
  j["wall_s"] = wall_s;
  j["mlups"] = o.mlups;
  j["timing"] = flow::phaseTimingJson();
  j["grid"] = f.grid;
  if (!o.checkpoint.is_null()) j["checkpoint"] = o.checkpoint;
  j["t_end_s"] = ts.size() ? ts.t_s.back() : 0.0;
  if (vtk) j["vtk"] = {{"snapshots", vtk->snapshots()}, {"bytes", double(vtk->totalBytes())}};
  if (!o.failure.empty()) j["error"] = o.failure;
  const int done = ts.size() ? int(std::floor(ts.t_s.back() / p.T + 1e-9)) : 0;
  j["periods_done"] = done;
  std::vector<nlohmann::json> per;
  for (int k = 1; k <= std::min(done, c.periods); ++k) {
    nlohmann::json pj;
    fillSummary(pj, coupling::cycleAverages(ts, c.frequency_Hz, k, k), k, k);
    per.push_back(pj);
  }
  j["per_period"] = per;
  if (o.status == "finished") fillSummary(j, coupling::cycleAverages(ts, c.frequency_Hz, c.averageFirst, c.averageLast),
                                          c.averageFirst, c.averageLast);
  return j;
}

/// timeseries.csv and summary.json, each replaced atomically.
void publishOutputs(const fs::path& dir, const coupling::TimeSeries& ts, const nlohmann::json& summary) {
  writeTimeSeriesCsv((dir / "timeseries.csv").string(), ts);
  output::writeFileAtomically((dir / "summary.json").string(), summary.dump(2) + "\n");
}

/// The outputs while running (status "running"): at the end of a period or of each 1 % of the
/// steps, once at least 2 s of wall time have passed since the last time (so a slow run
/// publishes every period, a fast one does not spend its time rewriting files).
class Republisher {
 public:
  Republisher(long stepsPerPeriod, long total) : perPeriod_(stepsPerPeriod), percent_(std::max(1L, total / 100)) {}
  bool due(long step) {
    if (step % perPeriod_ != 0 && step % percent_ != 0) return false;
    if (wallSince(last_) < 2.0) return false;
    last_ = std::chrono::steady_clock::now();
    return true;
  }

 private:
  long perPeriod_, percent_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

bool lastRowBad(const coupling::TimeSeries& ts) {
  return ts.size() && (!std::isfinite(ts.lift_N.back()) || !std::isfinite(ts.theta_rad.back()));
}

std::string lossOfLoadsMessage(const FlappingCase& c, const Plan& p, const coupling::TimeSeries& ts) {
  const std::string fix = c.backend == Backend::QuasiSteady
                              ? "more quasi_steady.steps_per_period, or check the hinge and mass keys (a stiff hinge "
                                "on a light wing needs a smaller step)"
                              : "a smaller lbm.max_lattice_speed or more lbm.cells_per_chord";
  return fmt::format("the solution diverged (non-finite loads or pitch angle) at t = {:.4g} ms (period {:.2f}); try {}",
                     ts.t_s.back() * 1e3, ts.t_s.back() / p.T, fix);
}

/// One coupled step; an exception of the models (e.g. theta leaving a hinge table) ends the
/// run as "failed" with its message, so the outputs so far are still written.
bool advanceOrFail(coupling::FsiDriver& driver, Outcome& o) {
  try {
    kernels::PhaseScope timed(kernels::Phase::PitchOde);  // the backend's loads and the hooks time themselves
    return driver.advance();
  } catch (const std::exception& e) {
    o.status = "failed";
    o.failure = fmt::format("step {}: {}", driver.stepsTaken() + 1, e.what());
    return false;
  }
}

/// Runs the coupled steps, from wherever the driver stands (0, or a checkpoint's step), to the
/// end, a stop signal, a divergence or non-finite loads; checkpoints when due.
Outcome march(const FlappingCase& c, const Plan& p, const Flow& f, coupling::FsiDriver& driver, const RunOptions& opt,
              const std::function<void(Outcome)>& publish, RunCheckpoints& checkpoints) {
  Outcome o;
  const bool quiet = opt.quiet;
  flow::startPhaseTiming();
  Progress progress(quiet, driver.totalSteps(), p.T);
  Republisher republish(p.stepsPerPeriod, p.totalSteps);
  const auto tl = std::chrono::steady_clock::now();
  const long scanEvery = std::max(1L, p.stepsPerPeriod / 50), n0 = driver.stepsTaken();
  while (advanceOrFail(driver, o)) {
    const auto& ts = driver.series();
    const long n = driver.stepsTaken();
    const double w = wallSince(tl);
    o.mlups = f.cells * double(n - n0) / std::max(w, 1e-9) / 1e6;
    if (lastRowBad(ts)) {
      o.status = "diverged";
      o.failure = lossOfLoadsMessage(c, p, ts);
    } else if (f.divergence && n % scanEvery == 0) {
      if (const auto hit = f.divergence()) {
        o.status = "diverged";
        o.failure = describeDivergence(*hit, n, n * p.s.dt_s, p.T, c);
      }
    }
    int sig = stopRequested();
    if (f.agreeOnStop) sig = n % scanEvery == 0 ? f.agreeOnStop(sig) : 0;  // all ranks stop at one step
    if (sig && o.status == "finished") {
      o.status = "interrupted", o.signal = sig;
      o.failure = fmt::format("stopped by signal {} after step {} of {} (t = {:.4g} ms, period {:.2f})", sig, n,
                              driver.totalSteps(), n * p.s.dt_s * 1e3, n * p.s.dt_s / p.T);
    }
    if (o.status == "finished" && opt.maxSteps > 0 && n >= opt.maxSteps) o.status = "stopped";
    if (o.status != "finished") break;
    progress.update(n, n * p.s.dt_s, driver.pitch().theta_rad(), ts.size() ? ts.lift_N.back() : 0, w, o.mlups);
    if (checkpoints.due(n)) {
      kernels::PhaseScope timed(kernels::Phase::Output);
      o.checkpoint = checkpoints.write(n, n * p.s.dt_s);
    }
    if (republish.due(n) && n < driver.totalSteps()) {
      Outcome running = o;
      running.status = "running";
      publish(running);
    }
  }
  progress.done();
  if (f.advance) Kokkos::fence();
  o.loopWall_s = wallSince(tl);
  flow::stopPhaseTiming();
  return o;
}

void printResults(const FlappingCase& c, const Flow& f, const nlohmann::json& j, const RunResult& res, bool vtk) {
  fmt::print("results over periods {}-{} ({}):\n", c.averageFirst, c.averageLast, f.backend->name());
  fmt::print("  mean lift F_L      {:9.1f} uN  ({:.2f} mg)\n", res.meanLift_uN, j["mean_lift_mg"].get<double>());
  fmt::print("  mean sensor F_Z    {:9.1f} uN\n", j["mean_Fz_uN"].get<double>());
  fmt::print("  theta max / min    {:9.2f} / {:.2f} deg, phase lag to phi {:.1f} deg\n", res.thetaMax_deg,
             j["theta_min_deg"].get<double>(), j["theta_phase_deg"].get<double>());
  fmt::print("  mean power         {:9.3f} mW (aero {:.3f}, inertial {:.3f}, hinge {:.3f})\n", res.meanPower_mW,
             j["mean_power_aero_mW"].get<double>(), j["mean_power_inertial_mW"].get<double>(),
             j["mean_power_hinge_mW"].get<double>());
  fmt::print("  centre of pressure y/R = {:.3f}, z/c_max = {:.3f}\n", j["cop_y_hat"].get<double>(),
             j["cop_z_hat"].get<double>());
  if (f.cells > 0) fmt::print("  {}\n", flow::phaseTimingLine());
  fmt::print("  wall time {:.1f} s{}\n", res.wall_s, f.cells > 0 ? fmt::format(", {:.1f} MLUPS", res.mlups) : "");
  fmt::print("outputs in {}/: case.toml, timeseries.csv, summary.json{}{}\n", res.outDir, c.plots ? ", plots/" : "",
             vtk ? ", vtk/flow.pvd, vtk/wing.pvd" : "");
}

void makePlots(const std::string& dir, bool quiet) {
  std::string why;
  if (cli::plottingAvailable(&why)) {
    if (cli::plotRun(dir) != 0) fmt::print(stderr, "warning: plotting failed (see above); the data are in {}\n", dir);
  } else if (!quiet) {
    fmt::print("note: no plots ({})\n", why);
  }
}

/// Checkpoints every output.checkpoint_every_periods (in whole steps, at least 1) and/or
/// output.checkpoint_every_minutes.
CheckpointSchedule checkpointSchedule(const FlappingCase& c, const Plan& p) {
  const long every = c.checkpointEveryPeriods > 0
                         ? std::max(1L, std::lround(c.checkpointEveryPeriods * double(p.stepsPerPeriod)))
                         : 0;
  return CheckpointSchedule(every, c.checkpointEveryMinutes, p.totalSteps);
}

/// Where a run that did not finish stopped, what it left and how to go on.
void printEarlyEnd(const FlappingCase& c, const Outcome& o, const std::string& outDir) {
  if (o.status == "interrupted" && !o.checkpoint.is_null())
    fmt::print(stderr, "{}; summary.json (status \"interrupted\"), timeseries.csv so far and {} in {}/; to "
               "continue: wingbeat run {} --restart {}\n", o.failure, kCheckpointName, outDir, c.sourcePath, outDir);
  else if (o.status == "interrupted")
    fmt::print(stderr, "{}; summary.json (status \"interrupted\") and timeseries.csv so far in {}/; to start "
               "again, rerun with --overwrite\n", o.failure, outDir);
  else
    fmt::print(stderr, "error: {}; outputs so far in {}/\n", o.failure, outDir);
}

/// The summary of the whole run; a failure of the cycle averages turns the status to "failed".
nlohmann::json finalSummary(const FlappingCase& c, const Plan& p, const Flow& f, const coupling::TimeSeries& ts,
                            Outcome& o, double wall, const output::FlowSnapshotWriter* vtk) {
  try {
    return buildSummary(c, p, f, ts, o, wall, vtk);
  } catch (const std::exception& e) {
    o.status = "failed";
    o.failure = std::string("cycle averages: ") + e.what();
    return buildSummary(c, p, f, ts, o, wall, vtk);
  }
}

/// Several ranks: every rank must continue from the same step (each loads its own checkpoint).
void refuseUnevenRestart(long step) {
  double lo = 0, hi = 0;
  parallel::minMaxOverRanks(double(step), lo, hi);
  if (lo != hi)
    throw CaseError(fmt::format("the ranks' newest checkpoints are at different steps ({:.0f} ... {:.0f}); restart "
                                "from a folder whose ranks/ checkpoints were written together",
                                lo, hi));
}

/// Several ranks: summary.json records the rank count and whether every rank ended with the
/// same pitch angle (the ranks integrate the pitch ODE each from the same reduced loads).
void addRankAgreement(nlohmann::json& j, double theta_rad, bool quiet) {
  if (parallel::worldSize() == 1) return;
  double lo = 0, hi = 0;
  parallel::minMaxOverRanks(theta_rad, lo, hi);
  j["ranks"] = parallel::worldSize();
  j["ranks_theta_spread_rad"] = hi - lo;
  if (hi != lo && parallel::rootRank())
    fmt::print(stderr, "warning: the ranks ended with pitch angles {:.17g} ... {:.17g} rad\n", lo, hi);
  else if (!quiet)
    fmt::print("{} ranks ended with the same pitch angle\n", parallel::worldSize());
}

}  // namespace

void checkFlappingCase(const FlappingCase& c, int threads, int ranks) {
  RunOptions opt;
  opt.threads = threads;
  opt.ranks = ranks;
  (void)planRun(c, opt);
}

RunResult runFlappingCase(const FlappingCase& c, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool root = parallel::rootRank();  // with several ranks, rank 0 writes and prints
  RunOptions opt = options;
  opt.quiet = opt.quiet || !root;
  if (root)
    for (const auto& w : caseWarnings(c)) fmt::print(stderr, "warning: {}: {}\n", c.sourcePath, w);
  Plan p = planRun(c, opt);  // every refusal happens here, before OUT is touched
  const CheckpointIdentity ckId = checkpointIdentity(c, p);
  std::optional<FoundCheckpoint> resume;
  std::optional<RunDirectory> dirLock;
  openOnRootFirst([&] {
    if (!opt.restartDir.empty()) resume = findRestartCheckpoint(p.dir, ckId);  // reads only
    dirLock.emplace(p.dir, opt.overwrite, resume.has_value());
  });
  const RunDirectory& dir = *dirLock;
  if (root) output::writeFileAtomically((dir / "case.toml").string(), c.resolvedToml());
  output::SnapshotSchedule schedule;
  auto vtk = makeSnapshotWriter(c, p, schedule);
  const Flow f = buildFlow(c, p, vtk.get(), opt.quiet);
  if (!opt.quiet) printCaseLine(c, p, f);

  coupling::FsiDriver driver(p.s, f.backend);
  bool snapshotDue = false;  // due, and waiting for the levels to be at one time
  if (f.advance) driver.onStep([&](const coupling::StepInfo& info) {
      snapshotDue = snapshotDue || (f.snapshot && schedule.due(info.step, info.dt_s));
      if (snapshotDue && (!f.snapshotReady || f.snapshotReady())) {
        f.snapshot(info.t_s, info.state);
        snapshotDue = false;
      }
      f.advance();
    });
  RunCheckpoints checkpoints(dir.path(), ckId, RunState{&driver, f.save, f.load, &snapshotDue, vtk.get()},
                             checkpointSchedule(c, p), opt.quiet);
  if (resume) checkpoints.load(*resume, p.T);  // then the same loop as from step 0
  refuseUnevenRestart(driver.stepsTaken());
  const long stepsAtStart = driver.stepsTaken();  // a restart's halo counts start there
  StopSignalScope signals;
  auto publish = [&](Outcome o) {
    if (root)
      publishOutputs(dir.path(), driver.series(), finalSummary(c, p, f, driver.series(), o, wallSince(t0), vtk.get()));
  };
  Outcome o = march(c, p, f, driver, opt, publish, checkpoints);
  const long n = driver.stepsTaken();
  if (o.status == "interrupted") o.checkpoint = checkpoints.writeOnStop(n, double(n) * p.s.dt_s);
  nlohmann::json j = finalSummary(c, p, f, driver.series(), o, wallSince(t0), vtk.get());
  addRankAgreement(j, driver.pitch().theta_rad(), opt.quiet);
  addRankTimings(j, opt.quiet);
  if (f.rankReport) j.update(f.rankReport(n - stepsAtStart));  // rank 0's figures
  if (root) publishOutputs(dir.path(), driver.series(), j);

  RunResult res{o.status, 0, 0, 0, wallSince(t0), o.mlups, dir.path().string(), o.signal};
  if (o.status == "stopped") return res;  // a step budget (bench): no averages, nothing to report
  if (o.status != "finished") {
    if (root) printEarlyEnd(c, o, res.outDir);
    return res;
  }
  res.meanLift_uN = j["mean_lift_uN"].get<double>();
  res.thetaMax_deg = j["theta_max_deg"].get<double>();
  res.meanPower_mW = j["mean_power_mW"].get<double>();
  if (c.plots && root) makePlots(res.outDir, opt.quiet);
  if (!opt.quiet) printResults(c, f, j, res, vtk != nullptr);
  return res;
}

}  // namespace wingbeat
