// Implements: the options and dispatch of `wingbeat bench`:
//   bench [--n N --steps S --precision P --collision C]   bulk kernel, STREAM triad, roofline
//   bench --case CASE.toml [--steps N] [--set key=value]   coupled run vs bulk (src/bench/CaseBench.hpp)
//   bench --scaling [--out DIR ...]                         thread / size scans (src/bench/ScalingBench.hpp)
// and --json FILE: what bench prints as JSON (mlups; --case: bulk_mlups, share_of_bulk, timing).
// Units: MLUPS, GB/s, seconds.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>
#include "src/bench/CaseBench.hpp"
#include "src/bench/LatticeBench.hpp"
#include "src/bench/ScalingBench.hpp"

namespace wingbeat::cli {

struct BenchCommandOptions {
  bench::LatticeBenchOptions bulk;
  std::string precision = "float", collision = "cumulant";
  std::size_t streamMiB = 256;
  bool noStream = false;
  std::string casePath, jsonPath;
  std::vector<std::string> set;
  long steps = 0;  ///< 0: 20 bulk steps, 200 coupling steps
  bool scaling = false;
  bench::ScalingOptions scan;
};

/// Registers the options of `bench` on its subcommand.
void addBenchOptions(CLI::App& bench, BenchCommandOptions& o);

/// Runs the bench (Kokkos initialised by the caller); returns the exit code.
int benchCommand(BenchCommandOptions& o);

}  // namespace wingbeat::cli
