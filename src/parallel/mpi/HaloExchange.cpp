#include "src/parallel/mpi/HaloExchange.hpp"
#include <stdexcept>
#include <string>

namespace wingbeat::parallel {

namespace {
constexpr int kTagUp = 201;    ///< data moving to the upper neighbour (c_z = +1 populations)
constexpr int kTagDown = 202;  ///< data moving to the lower neighbour (c_z = -1 populations)

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw std::runtime_error(std::string(what) + ": " + std::string(text, std::size_t(len)));
}
}  // namespace

void HaloExchange::begin(const void* toLower, const void* toUpper, void* fromLower, void* fromUpper, int count,
                         MPI_Datatype type) {
  check(MPI_Irecv(fromLower, count, type, lower_, kTagUp, comm_, &req_[0]), "MPI_Irecv from the lower slab");
  check(MPI_Irecv(fromUpper, count, type, upper_, kTagDown, comm_, &req_[1]), "MPI_Irecv from the upper slab");
  check(MPI_Isend(toUpper, count, type, upper_, kTagUp, comm_, &req_[2]), "MPI_Isend to the upper slab");
  check(MPI_Isend(toLower, count, type, lower_, kTagDown, comm_, &req_[3]), "MPI_Isend to the lower slab");
}

void HaloExchange::progress() {
  int done = 0;
  check(MPI_Testall(int(req_.size()), req_.data(), &done, MPI_STATUSES_IGNORE), "MPI_Testall of the halo exchange");
}

void HaloExchange::finish() {
  check(MPI_Waitall(int(req_.size()), req_.data(), MPI_STATUSES_IGNORE), "MPI_Waitall of the halo exchange");
}

}  // namespace wingbeat::parallel
