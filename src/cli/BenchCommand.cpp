// Implements: src/cli/BenchCommand.hpp.
#include "src/cli/BenchCommand.hpp"
#include <Kokkos_Core.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include "output/AtomicFile.hpp"
#include "src/bench/StreamTriad.hpp"
#include "src/parallel/Ranks.hpp"

namespace wingbeat::cli {

void addBenchOptions(CLI::App& b, BenchCommandOptions& o) {
  b.add_option("--n", o.bulk.n, "cells per side of the bulk box")->check(CLI::Range(8, 1024));
  b.add_option("--steps", o.steps, "timed steps (default 20; --case: coupling steps, default 200)")
      ->check(CLI::Range(1, 10000000));
  b.add_option("--precision", o.precision, "float|double")->check(CLI::IsMember({"float", "double"}));
  b.add_option("--collision", o.collision, "cumulant|bgk")->check(CLI::IsMember({"cumulant", "bgk"}));
  b.add_option("--stream-mib", o.streamMiB, "STREAM array size in MiB")->check(CLI::Range(8, 8192));
  b.add_flag("--no-stream", o.noStream, "skip the STREAM triad");
  b.add_option("--case", o.casePath, "flapping case: the coupled run against the bulk kernel")->check(CLI::ExistingFile);
  b.add_option("--set", o.set, "case override key=value (repeat), e.g. lbm.cells_per_chord=8")->allow_extra_args(false);
  b.add_option("--json", o.jsonPath, "also write the results as JSON to this file");
  b.add_flag("--scaling", o.scaling, "thread and problem-size scans (child processes), JSON + CSV + plots");
  b.add_option("--out", o.scan.outDir, "--scaling: output directory");
  b.add_option("--max-threads", o.scan.maxThreads, "--scaling: threads 1..N (default all cores)")->check(CLI::Range(1, 4096));
  b.add_option("--sizes", o.scan.sizes, "--scaling: bulk box sides")->delimiter(',');
  b.add_option("--resolutions", o.scan.resolutions, "--scaling: cells per mean chord of the case")->delimiter(',');
  b.add_option("--ranks", o.scan.ranks, "--scaling: also the case on R ranks x (max threads / R) threads, e.g. 1,2")
      ->delimiter(',')
      ->check(CLI::Range(1, 4096));
  b.add_option("--launcher", o.scan.launcher, "--scaling --ranks: the MPI launcher before -np R (default \"mpirun --bind-to none\")");
  b.add_option("--case-steps", o.scan.caseSteps, "--scaling: coupling steps per case point")->check(CLI::Range(1, 1000000));
}

namespace {

int bulkBench(const BenchCommandOptions& o) {
  fmt::print("wingbeat bench: {}^3 periodic box, D3Q27 {} / {}, {} steps\n", o.bulk.n, o.collision, o.precision,
             o.bulk.steps);
  fmt::print("  execution space {}, threads {}\n", Kokkos::DefaultExecutionSpace::name(),
             Kokkos::DefaultExecutionSpace::concurrency());
  nlohmann::json j;
  double bw = 0;
  if (!o.noStream) {
    const auto st = bench::streamTriad(o.streamMiB << 20);
    bw = st.bandwidth_GBs;
    fmt::print("  STREAM triad bandwidth: {:.1f} GB/s (3 x {} MiB arrays, best of {})\n", bw, o.streamMiB,
               st.repetitions);
    j["stream_triad_GBs"] = bw;
  }
  const auto r = bench::latticeBench(o.bulk);
  fmt::print("  performance: {:.1f} MLUPS ({:.3f} s for {} steps)\n", r.mlups, r.wall_s, o.bulk.steps);
  fmt::print("  bytes per cell update (as implemented, A-B pull): {} B moved ({} B read + {} B written), "
             "{} B stored per cell\n",
             r.bytesPerCellMoved, r.bytesPerCellMoved / 2, r.bytesPerCellMoved / 2, r.bytesPerCellStored);
  j.update({{"mlups", r.mlups}, {"n", o.bulk.n}, {"steps", o.bulk.steps}, {"wall_s", r.wall_s},
            {"collision", o.collision}, {"precision", o.precision},
            {"threads", Kokkos::DefaultExecutionSpace::concurrency()}, {"bytes_per_cell_moved", r.bytesPerCellMoved}});
  if (bw > 0) {
    const double roof = bw * 1e9 / double(r.bytesPerCellMoved) / 1e6;
    fmt::print("  memory roofline: {:.1f} MLUPS; achieved fraction {:.3f} ({:.1f} GB/s effective)\n", roof,
               r.mlups / roof, r.mlups * 1e6 * r.bytesPerCellMoved / 1e9);
    j["roofline_mlups"] = roof;
    j["roofline_fraction"] = r.mlups / roof;
  }
  if (!o.jsonPath.empty()) output::writeFileAtomically(o.jsonPath, j.dump(2) + "\n");
  return 0;
}

}  // namespace

int benchCommand(BenchCommandOptions& o) {
  o.bulk.precision = precisionFromName(o.precision);
  o.bulk.collision = kernels::collisionFromName(o.collision);
  if (o.steps > 0 && o.casePath.empty()) o.bulk.steps = int(o.steps);
  if (o.scaling) {
    o.scan.collision = o.collision;
    o.scan.precision = o.precision;
    o.scan.threadsN = o.bulk.n;
    o.scan.bulkSteps = o.bulk.steps;
    if (!o.casePath.empty()) o.scan.casePath = o.casePath;
    o.scan.set = o.set;
    return bench::scalingBench(o.scan);
  }
  if (o.casePath.empty()) return bulkBench(o);
  bench::CaseBenchOptions co;
  co.casePath = o.casePath;
  co.set = o.set;
  co.steps = o.steps > 0 ? o.steps : 200;
  co.bulkN = o.bulk.n;
  const bool root = parallel::rootRank();  // several ranks: rank 0 reports
  if (root)
    fmt::print("wingbeat bench --case {}: {} coupling steps, {} ranks x {} threads\n", o.casePath, co.steps,
               parallel::worldSize(), Kokkos::DefaultExecutionSpace::concurrency());
  const auto r = bench::caseBench(co);
  if (root) fmt::print("{}", r.text());
  if (root && !o.jsonPath.empty()) output::writeFileAtomically(o.jsonPath, r.json().dump(2) + "\n");
  return 0;
}

}  // namespace wingbeat::cli
