// Implements: src/cli/HostThreads.hpp.
#include "src/cli/HostThreads.hpp"
#include <Kokkos_Core.hpp>
#include <fmt/format.h>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace wingbeat::cli {

std::string checkThreads(const std::string& s) {
  const unsigned hw = std::thread::hardware_concurrency();
  int n = 0;
  try {
    std::size_t pos = 0;
    n = std::stoi(s, &pos);
    if (pos != s.size()) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    return "--threads " + s + ": not an integer";
  }
  if (n < 1) return "--threads " + s + ": must be at least 1";
  if (hw > 0 && unsigned(n) > hw)
    return fmt::format("--threads {}: this machine has {} hardware threads; give at most {}", n, hw, hw);
  return {};
}

KokkosSession::KokkosSession(int threads) {
  // libgomp already read OMP_PROC_BIND at load time; unset means "false" (no binding).
  // Saying so silences Kokkos' advice; set OMP_PROC_BIND=spread OMP_PLACES=threads to bind.
  setenv("OMP_PROC_BIND", "false", 0);
  Kokkos::InitArguments args;
  args.num_threads = threads;
  Kokkos::initialize(args);
}

KokkosSession::~KokkosSession() { Kokkos::finalize(); }

std::string execSpaceName() { return Kokkos::DefaultExecutionSpace::name(); }
int concurrency() { return Kokkos::DefaultExecutionSpace::concurrency(); }

}  // namespace wingbeat::cli
