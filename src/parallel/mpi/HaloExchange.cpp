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
  begin(toLower, count, toUpper, count, fromLower, count, fromUpper, count, type);
}

void HaloExchange::begin(const void* toLower, int nToLower, const void* toUpper, int nToUpper, void* fromLower,
                         int nFromLower, void* fromUpper, int nFromUpper, MPI_Datatype type) {
  req_.fill(MPI_REQUEST_NULL);
  if (nFromLower > 0)
    check(MPI_Irecv(fromLower, nFromLower, type, lower_, kTagUp, comm_, &req_[0]), "MPI_Irecv from the lower slab");
  if (nFromUpper > 0)
    check(MPI_Irecv(fromUpper, nFromUpper, type, upper_, kTagDown, comm_, &req_[1]), "MPI_Irecv from the upper slab");
  if (nToUpper > 0)
    check(MPI_Isend(toUpper, nToUpper, type, upper_, kTagUp, comm_, &req_[2]), "MPI_Isend to the upper slab");
  if (nToLower > 0)
    check(MPI_Isend(toLower, nToLower, type, lower_, kTagDown, comm_, &req_[3]), "MPI_Isend to the lower slab");
}

void HaloExchange::progress() {
  int done = 0;
  check(MPI_Testall(int(req_.size()), req_.data(), &done, MPI_STATUSES_IGNORE), "MPI_Testall of the halo exchange");
}

void HaloExchange::finish() {
  check(MPI_Waitall(int(req_.size()), req_.data(), MPI_STATUSES_IGNORE), "MPI_Waitall of the halo exchange");
}

}  // namespace wingbeat::parallel
