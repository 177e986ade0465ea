// Implements: the process's place among the MPI ranks of a run, for code that must also build
// and run without MPI (-DWINGBEAT_MPI=OFF, or a plain `wingbeat run` without a launcher).
// MPI is initialised only when a launcher started the process (mpirun / mpiexec / srun set
// OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK), so a plain run never touches MPI. Without MPI
// every query answers as the only rank and the reductions return their argument.
// Test: tests/parallel (ctest label mpi) and tests/src/test_Ranks.cpp.
#pragma once
#include <vector>

namespace wingbeat::parallel {

/// True when an MPI launcher started this process (see the header).
bool launchedByMpi();
/// MPI_Init_thread (MPI_THREAD_FUNNELED) when built with MPI and launchedByMpi(); else nothing.
void initialiseRanks(int& argc, char**& argv);
/// MPI_Finalize when initialiseRanks() initialised MPI.
void finaliseRanks();
/// Aborts every rank with `code` (MPI_Abort) when several ranks run; else returns.
void abortRanks(int code);

int worldRank();
int worldSize();
inline bool rootRank() { return worldRank() == 0; }

/// Largest v over the ranks (v itself with one rank). Collective.
int maxOverRanks(int v);
/// Smallest and largest v over the ranks. Collective.
void minMaxOverRanks(double v, double& lo, double& hi);
/// Sum of v over the ranks (v itself with one rank). Collective.
double sumOverRanks(double v);
/// Rank 0's v on every rank. Collective.
int fromRoot(int v);
/// Every rank's `v` (all of the same length) on rank 0, rank by rank; empty on the other
/// ranks; `v` itself with one rank. Collective.
std::vector<double> gatherOnRoot(const std::vector<double>& v);

}  // namespace wingbeat::parallel
