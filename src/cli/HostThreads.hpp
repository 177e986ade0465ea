// Implements: the host thread pool of the commands that compute: the check of the global
// --threads option and the Kokkos session (initialise on construction, finalise on destruction).
#pragma once
#include <string>

namespace wingbeat::cli {

/// --threads: 1 ... the hardware's threads (Kokkos' OpenMP pool cannot grow beyond what it was
/// sized for, and 0 would silently mean "default"). Returns the error text, empty when valid.
std::string checkThreads(const std::string& s);

/// Kokkos initialised with `threads` host threads (-1: OMP_NUM_THREADS or all cores) for the
/// lifetime of the object.
struct KokkosSession {
  explicit KokkosSession(int threads);
  ~KokkosSession();
  KokkosSession(const KokkosSession&) = delete;
  KokkosSession& operator=(const KokkosSession&) = delete;
};

/// Name of the default execution space (e.g. "OpenMP").
std::string execSpaceName();
/// Threads of the default execution space.
int concurrency();

}  // namespace wingbeat::cli
