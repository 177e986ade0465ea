// Implements: src/run/Checkpoint.hpp.
#include "src/run/Checkpoint.hpp"
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <memory>
#include <stdexcept>

namespace wingbeat {
namespace {

constexpr char kMagic[8] = {'W', 'B', 'C', 'K', 'P', 'T', '\0', '\1'};
constexpr std::uint64_t kFnvPrime = 1099511628211ull;
constexpr std::uint32_t kMaxName = 256;

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

bool readExact(std::FILE* f, void* data, std::size_t bytes) { return std::fread(data, 1, bytes, f) == bytes; }

}  // namespace

std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * kFnvPrime;
  return h;
}

CheckpointWriter::CheckpointWriter(const std::string& path) : path_(path), f_(std::fopen(path.c_str(), "wb")) {
  if (!f_) throw std::runtime_error(fmt::format("cannot create {}: {}", path, std::strerror(errno)));
  put(kMagic, sizeof kMagic);
}

CheckpointWriter::~CheckpointWriter() {
  if (f_) std::fclose(f_);
}

void CheckpointWriter::put(const void* data, std::size_t bytes) {
  if (bytes && std::fwrite(data, 1, bytes, f_) != bytes)
    throw std::runtime_error(fmt::format("cannot write {}: {}", path_, std::strerror(errno)));
  hash_ = fnv1a(data, bytes, hash_);
  bytes_ += bytes;
}

void CheckpointWriter::raw(const std::string& name, const void* data, std::size_t bytes) {
  if (name.empty() || name.size() > kMaxName) throw std::logic_error("checkpoint section name: " + name);
  const std::uint32_t n = std::uint32_t(name.size());
  const std::uint64_t b = bytes;
  put(&n, sizeof n);
  put(name.data(), n);
  put(&b, sizeof b);
  put(data, bytes);
}

void CheckpointWriter::finish() {
  const std::uint64_t sum = hash_;
  raw("end", &sum, sizeof sum);
  const bool ok = std::fflush(f_) == 0 && ::fsync(::fileno(f_)) == 0;
  const int err = errno;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok || !closed) throw std::runtime_error(fmt::format("cannot write {}: {}", path_, std::strerror(err)));
}

CheckpointReader::CheckpointReader(const std::string& path) : path_(path), f_(std::fopen(path.c_str(), "rb")) {
  if (!f_) throw std::runtime_error(fmt::format("cannot open {}: {}", path, std::strerror(errno)));
  char m[sizeof kMagic];
  if (!readExact(f_, m, sizeof m) || std::memcmp(m, kMagic, sizeof m) != 0) {
    std::fclose(f_);
    f_ = nullptr;
    throw std::runtime_error(path + " is not a wingbeat checkpoint");
  }
}

CheckpointReader::~CheckpointReader() {
  if (f_) std::fclose(f_);
}

bool CheckpointReader::readName(std::string& name, std::uint64_t& bytes) {
  std::uint32_t n = 0;
  if (!readExact(f_, &n, sizeof n) || n == 0 || n > kMaxName) return false;
  name.resize(n);
  return readExact(f_, name.data(), n) && readExact(f_, &bytes, sizeof bytes);
}

std::size_t CheckpointReader::nextBytes(const std::string& name) {
  if (!havePending_) {
    if (!readName(pendingName_, pendingBytes_))
      throw std::runtime_error(fmt::format("{}: truncated before section '{}'", path_, name));
    havePending_ = true;
  }
  if (pendingName_ != name)
    throw std::runtime_error(fmt::format("{}: section '{}' where '{}' was expected", path_, pendingName_, name));
  return std::size_t(pendingBytes_);
}

void CheckpointReader::raw(const std::string& name, void* data, std::size_t bytes) {
  const std::size_t have = nextBytes(name);
  if (have != bytes)
    throw std::runtime_error(fmt::format("{}: section '{}' holds {} bytes, {} expected", path_, name, have, bytes));
  havePending_ = false;
  if (!readExact(f_, data, bytes)) throw std::runtime_error(fmt::format("{}: section '{}' is truncated", path_, name));
}

std::string CheckpointReader::verify(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) return fmt::format("cannot open it ({})", std::strerror(errno));
  std::vector<char> buf(1 << 20);
  char m[sizeof kMagic];
  if (!readExact(f.get(), m, sizeof m) || std::memcmp(m, kMagic, sizeof m) != 0) return "not a wingbeat checkpoint";
  std::uint64_t h = fnv1a(m, sizeof m);
  for (;;) {
    std::uint32_t n = 0;
    std::uint64_t bytes = 0;
    std::string name;
    if (!readExact(f.get(), &n, sizeof n) || n == 0 || n > kMaxName) return "truncated or damaged (no end section)";
    name.resize(n);
    if (!readExact(f.get(), name.data(), n) || !readExact(f.get(), &bytes, sizeof bytes))
      return "truncated or damaged (no end section)";
    if (name == "end") {
      std::uint64_t sum = 0;
      if (bytes != sizeof sum || !readExact(f.get(), &sum, sizeof sum)) return "truncated end section";
      return sum == h ? "" : "checksum mismatch (damaged)";
    }
    h = fnv1a(&n, sizeof n, h);
    h = fnv1a(name.data(), n, h);
    h = fnv1a(&bytes, sizeof bytes, h);
    while (bytes > 0) {
      const std::size_t k = std::size_t(std::min<std::uint64_t>(bytes, buf.size()));
      if (!readExact(f.get(), buf.data(), k)) return fmt::format("truncated in section '{}'", name);
      h = fnv1a(buf.data(), k, h);
      bytes -= k;
    }
  }
}

std::vector<CheckpointReader::Section> CheckpointReader::sections(const std::string& path) {
  if (const std::string bad = verify(path); !bad.empty()) throw std::runtime_error(path + ": " + bad);
  CheckpointReader r(path);
  std::vector<Section> out;
  for (;;) {
    Section s;
    if (!r.readName(s.name, s.bytes)) throw std::runtime_error(path + ": damaged");
    std::vector<char> data(s.bytes);
    if (!readExact(r.f_, data.data(), data.size())) throw std::runtime_error(path + ": truncated");
    s.hash = fnv1a(data.data(), data.size());
    out.push_back(s);
    if (s.name == "end") return out;
  }
}

std::string CheckpointReader::headerText(const std::string& path) {
  CheckpointReader r(path);
  std::string s;
  r.text("header", s);
  return s;
}

}  // namespace wingbeat
