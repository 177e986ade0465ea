#include "src/parallel/Ranks.hpp"
#include <cstdlib>
#include <initializer_list>
#if defined(WINGBEAT_HAVE_MPI)
#include <mpi.h>
#endif

namespace wingbeat::parallel {

namespace {
bool g_initialised = false;
int g_rank = 0, g_size = 1;
}  // namespace

bool launchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

#if defined(WINGBEAT_HAVE_MPI)
void initialiseRanks(int& argc, char**& argv) {
  if (g_initialised || !launchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  g_initialised = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}
void finaliseRanks() {
  if (!g_initialised) return;
  MPI_Finalize();
  g_initialised = false;
}
void abortRanks(int code) {
  if (g_initialised && g_size > 1) MPI_Abort(MPI_COMM_WORLD, code);
}
int maxOverRanks(int v) {
  if (g_size > 1) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return v;
}
void minMaxOverRanks(double v, double& lo, double& hi) {
  lo = hi = v;
  if (g_size == 1) return;
  MPI_Allreduce(&v, &lo, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(&v, &hi, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}
double sumOverRanks(double v) {
  if (g_size > 1) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return v;
}
int fromRoot(int v) {
  if (g_size > 1) MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return v;
}
std::vector<double> gatherOnRoot(const std::vector<double>& v) {
  if (g_size == 1) return v;
  std::vector<double> all(g_rank == 0 ? v.size() * std::size_t(g_size) : 0);
  MPI_Gather(v.data(), int(v.size()), MPI_DOUBLE, all.data(), int(v.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}
#else
double sumOverRanks(double v) { return v; }
int fromRoot(int v) { return v; }
std::vector<double> gatherOnRoot(const std::vector<double>& v) { return v; }
void initialiseRanks(int&, char**&) {}
void finaliseRanks() {}
void abortRanks(int) {}
int maxOverRanks(int v) { return v; }
void minMaxOverRanks(double v, double& lo, double& hi) { lo = hi = v; }
#endif

int worldRank() { return g_rank; }
int worldSize() { return g_size; }

}  // namespace wingbeat::parallel
