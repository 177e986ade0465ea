#include "output/FlowSnapshotWriter.hpp"
#include <fmt/format.h>
#include <filesystem>
#include <stdexcept>

namespace wingbeat::output {

namespace fs = std::filesystem;

FlowSnapshotWriter::FlowSnapshotWriter(std::string directory, SnapshotOptions options)
    : dir_(std::move(directory)), options_(std::move(options)),
      flowPvd_((fs::path(dir_) / (options_.flowName + ".pvd")).string(),
               (fs::path(dir_) / (options_.flowName + ".vthb.series")).string()),
      wingPvd_((fs::path(dir_) / (options_.wingName + ".pvd")).string(),
               (fs::path(dir_) / (options_.wingName + ".vtp.series")).string()) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("FlowSnapshotWriter: cannot create " + dir_ + ": " + ec.message());
}

void FlowSnapshotWriter::resume(int count, std::uintmax_t total, std::vector<PvdSeries::Entry> flow,
                                std::vector<PvdSeries::Entry> wing) {
  count_ = count;
  total_ = total;
  if (!flow.empty()) flowPvd_.restore(std::move(flow));
  if (!wing.empty()) wingPvd_.restore(std::move(wing));
}

std::string FlowSnapshotWriter::fileName(const std::string& stem, const char* extension) const {
  return fmt::format("{}_{:06d}{}", stem, count_, extension);
}

void FlowSnapshotWriter::addWing(double time_s, const WingSurface& wing, SnapshotBytes& b) {
  const std::string name = fileName(options_.wingName, ".vtp");
  b.wing = writeWingSurfaceVtp((fs::path(dir_) / name).string(), wing, time_s);
  b.collections += wingPvd_.add(time_s, name);
}

SnapshotBytes FlowSnapshotWriter::close(const SnapshotBytes& b) {
  ++count_;
  total_ += b.total();
  return b;
}

SnapshotBytes FlowSnapshotWriter::write(double time_s, const std::vector<ImageLevel>& levels, const WingSurface* wing) {
  SnapshotBytes b;
  if (!levels.empty()) {
    const std::string name = fileName(options_.flowName, ".vthb");
    b.flow = writeImageLevels((fs::path(dir_) / name).string(), levels, time_s, options_.image);
    b.collections += flowPvd_.add(time_s, name);
  }
  if (wing) addWing(time_s, *wing, b);
  return close(b);
}

SnapshotBytes FlowSnapshotWriter::writePieces(double time_s, const std::vector<ImageLevel>& pieces,
                                              const WingSurface& wing) {
  if (!options_.controller) throw std::logic_error("FlowSnapshotWriter::writePieces needs SnapshotOptions::controller");
  SnapshotBytes b;
  const bool root = options_.controller->GetLocalProcessId() == 0;
  if (!pieces.empty()) {
    const std::string name = fileName(options_.flowName, ".vthb");
    b.flow = writeImageLevelPieces((fs::path(dir_) / name).string(), pieces, time_s, options_.controller, options_.image);
    if (root) b.collections += flowPvd_.add(time_s, name);
  }
  if (root) addWing(time_s, wing, b);
  return close(b);
}

}  // namespace wingbeat::output
