// wingbeat_mpi: the MPI-decomposed lattice (src/parallel/mpi/), run under mpirun.
//   mpirun -np P wingbeat_mpi [--threads T] taylor-green [--n N | --nx --ny --nz] [--steps S]
//          [--precision float|double] [--collision cumulant|bgk] [--verify] [--json FILE]
//   mpirun -np P wingbeat_mpi nested [--levels 2|3] [--steps S] [--nz N] [--axis y|z] [--precision float|double]
//   wingbeat_mpi projection --rank-mlups R [--bandwidth GBs] [--latency us] [--strong N]...
//          [--weak N] [--csv FILE]
// verify: gathered populations vs one process, exit 1 unless bit-identical; otherwise a bench
// (MLUPS, halo bytes and exchange time per step). nested: a nested hierarchy split over the
// ranks against the whole one (src/parallel/mpi/MpiNestedCheck.hpp), exit 1 unless every owned
// population of every level is bit-identical and each was compared once. projection: the scaling model of
// src/parallel/ScalingProjection.hpp (strong: N^3 boxes, weak: N^3 per rank; 1..64 ranks, slab
// and block), a table labelled as a projection. Output from rank 0 only. Exit 2 for bad
// input (also more ranks than z planes), on every rank.
#include <mpi.h>
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>
#include <fmt/format.h>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>
#include "src/parallel/ScalingProjection.hpp"
#include "src/parallel/mpi/MpiNestedCheck.hpp"
#include "src/parallel/mpi/MpiTaylorGreen.hpp"

namespace {

void writeJson(const std::string& path, const wingbeat::parallel::MpiTaylorGreenOptions& o,
               const wingbeat::parallel::MpiTaylorGreenReport& r) {
  nlohmann::json j{{"nx", o.nx}, {"ny", o.ny}, {"nz", o.nz}, {"steps", o.steps}, {"precision", o.precision},
                   {"collision", o.collision}, {"ranks", r.ranks}, {"threads", r.threads}, {"mlups", r.mlups},
                   {"wall_s", r.wall_s}, {"halo_bytes_per_step", r.haloBytesPerStep},
                   {"exchange_s_per_step", r.exchange_s}, {"wait_s_per_step", r.wait_s}};
  if (r.verified) j.update({{"compared", r.compared}, {"mismatches", r.mismatches}});
  std::ofstream(path) << j.dump(2) << "\n";
}

int runTaylorGreen(const wingbeat::parallel::MpiTaylorGreenOptions& o, const std::string& json, int rank) {
  const auto r = wingbeat::parallel::runMpiTaylorGreen(MPI_COMM_WORLD, o);
  if (rank != 0) return 0;
  std::cout << wingbeat::parallel::reportText(o, r) << std::flush;
  if (!json.empty()) writeJson(json, o, r);
  return r.verified && r.mismatches != 0 ? 1 : 0;
}

/// `nested`: Kokkos up, the check, its report on rank 0; exit 0 / 1 (a mismatch) / 2 (refused).
int runNested(const wingbeat::parallel::MpiNestedOptions& o, int threads, int rank) {
  setenv("OMP_PROC_BIND", "false", 0);
  Kokkos::InitArguments args;
  args.num_threads = threads;
  Kokkos::initialize(args);
  int rc = 0;
  try {
    const auto r = wingbeat::parallel::runMpiNestedCheck(MPI_COMM_WORLD, o);
    if (rank == 0) std::cout << wingbeat::parallel::reportText(o, r) << std::flush;
    rc = r.mismatches == 0 && r.compared == r.expected ? 0 : 1;
  } catch (const std::invalid_argument& e) {
    if (rank == 0) std::cerr << "error: " << e.what() << "\n";
    rc = 2;
  }
  Kokkos::finalize();
  MPI_Finalize();
  return rc;
}

struct ProjectionOptions {
  wingbeat::parallel::ProjectionAssumptions a;
  std::vector<int> strong{227, 512};
  int weak = 128;
  std::string csv;
};

void addProjectionOptions(CLI::App& p, ProjectionOptions& o) {
  p.add_option("--rank-mlups", o.a.rankMlups, "measured bulk rate of one rank (MLUPS)")->required()->check(CLI::PositiveNumber);
  p.add_option("--bandwidth", o.a.bandwidth_GBs, "network bandwidth per rank and direction, GB/s (default 12.5)")
      ->check(CLI::PositiveNumber);
  p.add_option("--latency", o.a.latency_us, "latency per message, us (default 2)")->check(CLI::NonNegativeNumber);
  p.add_option("--value-bytes", o.a.valueBytes, "bytes per population: 4 float, 8 double")->check(CLI::IsMember({4, 8}));
  p.add_option("--strong", o.strong, "strong scaling of N^3 boxes (default 227 512)")->check(CLI::Range(8, 100000));
  p.add_option("--weak", o.weak, "weak scaling with N^3 cells per rank (default 128)")->check(CLI::Range(8, 100000));
  p.add_option("--csv", o.csv, "also write the rows as CSV");
}

int runProjection(ProjectionOptions o) {
  using namespace wingbeat::parallel;
  o.a.bytesPerCellMoved = 2 * 27 * o.a.valueBytes;
  const std::vector<int> ranks{1, 2, 4, 8, 16, 32, 64};
  std::vector<ProjectionRow> rows;
  for (auto d : {Decomposition::Slab, Decomposition::Block}) {
    for (int n : o.strong) {
      const auto r = projectStrong(o.a, {n, n, n}, ranks, d, fmt::format("strong {}^3", n));
      rows.insert(rows.end(), r.begin(), r.end());
    }
    const auto w = projectWeak(o.a, {o.weak, o.weak, o.weak}, ranks, d, fmt::format("weak {}^3 per rank", o.weak));
    rows.insert(rows.end(), w.begin(), w.end());
  }
  std::cout << projectionTable(o.a, rows);
  if (!o.csv.empty()) std::ofstream(o.csv) << projectionCsv(o.a, rows);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, rc = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  CLI::App app{"wingbeat_mpi: the MPI-decomposed lattice"};
  app.require_subcommand(1);
  int threads = -1, n = 0;
  app.add_option("--threads", threads, "host threads per rank (default: OMP_NUM_THREADS)")->check(CLI::PositiveNumber);
  auto* tg = app.add_subcommand("taylor-green", "periodic 3D Taylor-Green box in z slabs: --verify or bench");
  wingbeat::parallel::MpiTaylorGreenOptions o;
  std::string json;
  tg->add_option("--n", n, "cells per side (sets nx, ny, nz)")->check(CLI::Range(1, 2048));
  tg->add_option("--nx", o.nx, "cells along x")->check(CLI::Range(1, 2048));
  tg->add_option("--ny", o.ny, "cells along y")->check(CLI::Range(1, 2048));
  tg->add_option("--nz", o.nz, "cells along z, the split axis")->check(CLI::Range(1, 2048));
  tg->add_option("--steps", o.steps, "time steps")->check(CLI::Range(1, 1000000));
  tg->add_option("--precision", o.precision)->check(CLI::IsMember({"float", "double"}));
  tg->add_option("--collision", o.collision)->check(CLI::IsMember({"cumulant", "bgk"}));
  tg->add_flag("--verify", o.verify, "compare with one process, bit for bit");
  tg->add_option("--json", json, "also write the result as JSON (rank 0)");
  auto* nested = app.add_subcommand("nested", "nested hierarchy in y or z slabs against the whole one, bit for bit");
  wingbeat::parallel::MpiNestedOptions no;
  nested->add_option("--levels", no.levels, "refinement levels")->check(CLI::Range(2, 3));
  nested->add_option("--steps", no.steps, "level-0 steps")->check(CLI::Range(0, 1000));
  nested->add_option("--nz", no.nz, "level-0 planes along the split axis")->check(CLI::Range(12, 512));
  nested->add_option_function<std::string>("--axis", [&no](const std::string& a) { no.axis = a == "y" ? 1 : 2; },
                                           "the split axis, y or z (default z)")
      ->check(CLI::IsMember({"y", "z"}));
  nested->add_option("--precision", no.precision)->check(CLI::IsMember({"float", "double"}));
  auto* proj = app.add_subcommand("projection", "PROJECTED strong/weak scaling from a measured rank rate (a model)");
  ProjectionOptions po;
  addProjectionOptions(*proj, po);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    rc = rank == 0 ? app.exit(e) : (e.get_exit_code() == 0 ? 0 : 2);
    MPI_Finalize();
    return rc == 0 ? 0 : 2;
  }
  if (*proj) {
    rc = rank == 0 ? runProjection(po) : 0;
    MPI_Finalize();
    return rc;
  }
  if (*nested) return runNested(no, threads, rank);
  if (n > 0) o.nx = o.ny = o.nz = n;
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  try {
    (void)wingbeat::parallel::costBalancedSlabs(wingbeat::parallel::uniformPlaneCost(o.nz, o.nx, o.ny), ranks);
  } catch (const std::invalid_argument& e) {  // refused before Kokkos starts its threads
    if (rank == 0) std::cerr << "error: " << e.what() << "\n";
    MPI_Finalize();
    return 2;
  }
  setenv("OMP_PROC_BIND", "false", 0);  // as `wingbeat`: no binding unless asked for
  Kokkos::InitArguments args;
  args.num_threads = threads;
  Kokkos::initialize(args);
  try {
    rc = runTaylorGreen(o, json, rank);
  } catch (const std::invalid_argument& e) {
    if (rank == 0) std::cerr << "error: " << e.what() << "\n";
    rc = 2;
  } catch (const std::exception& e) {
    std::cerr << fmt::format("error (rank {}): {}\n", rank, e.what());
    rc = 1;
  }
  Kokkos::finalize();
  MPI_Finalize();
  return rc;
}
