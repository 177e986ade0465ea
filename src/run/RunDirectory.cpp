// Implements: src/run/RunDirectory.hpp.
#include "src/run/RunDirectory.hpp"
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>
#include <cerrno>
#include <fmt/format.h>
#include <fstream>
#include "src/case/CaseReader.hpp"

namespace wingbeat {
namespace fs = std::filesystem;
namespace {

const char* const kOutputs[] = {"summary.json", "timeseries.csv", "vtk", "plots", "checkpoint.bin",
                                "checkpoint.prev.bin", "ranks", nullptr};

bool processAlive(long pid) { return pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno == EPERM); }

long lockHolder(const fs::path& lock) {
  std::ifstream in(lock);
  long pid = 0;
  in >> pid;
  return pid;
}

/// O_EXCL creation of the lock with our PID; a lock of a dead process is replaced once.
void takeLock(const fs::path& lock, const fs::path& dir) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(lock.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const std::string pid = std::to_string(long(::getpid())) + "\n";
      const bool ok = ::write(fd, pid.data(), pid.size()) == ssize_t(pid.size());
      ::close(fd);
      if (ok) return;
      throw std::runtime_error("cannot write the lock file " + lock.string());
    }
    if (errno != EEXIST) throw std::runtime_error("cannot create the lock file " + lock.string());
    const long pid = lockHolder(lock);
    if (processAlive(pid))
      throw CaseError(fmt::format("output folder {} is in use by a running wingbeat (PID {}, lock file {}); wait for "
                                  "it, or give another --out",
                                  dir.string(), pid, lock.string()));
    fs::remove(lock);  // stale: its process is gone
  }
  throw CaseError("cannot take the lock " + lock.string() + " (another run races for it); give another --out");
}

}  // namespace

void checkPlainName(const std::string& name, const std::string& sourcePath) {
  const bool bad = name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
                   name.find('\\') != std::string::npos || name.find('\0') != std::string::npos;
  if (bad)
    throw CaseError(fmt::format("{}: key 'case.name' = \"{}\": must be a plain folder name (no '/', no '..', not "
                                "absolute), the run goes to runs/<case.name>; use --out DIR for another place",
                                sourcePath, name));
}

const char* const* RunDirectory::outputNames() { return kOutputs; }

RunDirectory::RunDirectory(fs::path dir, bool overwrite, bool resume)
    : dir_(std::move(dir)), lock_(dir_ / ".wingbeat.lock") {
  fs::create_directories(dir_);
  takeLock(lock_, dir_);
  if (resume) {
    removeStaleTemporaries(dir_);
    return;
  }
  try {
    std::string found;
    for (auto n = kOutputs; *n; ++n)
      if (fs::exists(dir_ / *n)) found += (found.empty() ? "" : ", ") + std::string(*n);
    if (!found.empty() && !overwrite)
      throw CaseError(fmt::format("output folder {} holds another run's outputs ({}); give --overwrite to replace "
                                  "them{}, or another --out",
                                  dir_.string(), found,
                                  fs::exists(dir_ / "checkpoint.bin") || fs::exists(dir_ / "checkpoint.prev.bin")
                                      ? ", --restart " + dir_.string() + " to continue that run from its checkpoint"
                                      : std::string()));
    for (auto n = kOutputs; *n; ++n) fs::remove_all(dir_ / *n);
    removeStaleTemporaries(dir_);
  } catch (...) {
    fs::remove(lock_);
    throw;
  }
}

RunDirectory::~RunDirectory() {
  std::error_code ec;
  if (lockHolder(lock_) == long(::getpid())) fs::remove(lock_, ec);
}

void removeStaleTemporaries(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() > 1 && n[0] == '.' && n.find(".tmp-") != std::string::npos) fs::remove_all(e.path(), ec);
  }
}

}  // namespace wingbeat
