// Implements: the checkpoint file format of a run (src/run/RunCheckpoint.hpp decides what goes
// in and when): a magic "WBCKPT\0\1", then named sections, each
//   u32 name length, name bytes, u64 data bytes, data,
// in the order the writer visited them, and last the section "end" holding a 64-bit FNV-1a
// checksum of every byte before it, so a truncated or damaged file is recognised as such.
// The first section is "header", JSON text (RunCheckpoint.hpp). Numbers are stored in the
// host's byte order (the header names it).
// Stateful pieces take part through one member `template <class Ar> void checkpoint(Ar& ar)`
// that names their state with ar.value / ar.sequence / ar.view / ar.text; the same member
// saves (CheckpointWriter, Ar::loading = false) and loads (CheckpointReader, true), so the
// two cannot drift apart. Kokkos views go through a host mirror (create_mirror_view +
// deep_copy), so a device build writes the same file. The reader checks each section's name
// and size against what the loading piece asks for.
// Test: tests/src/test_Checkpoint.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

namespace wingbeat {

/// 64-bit FNV-1a over bytes, continuing from `h` (start: kFnvOffset).
constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h = kFnvOffset);

class CheckpointWriter {
 public:
  static constexpr bool loading = false;
  /// Opens `path` for writing (truncates) and writes the magic.
  explicit CheckpointWriter(const std::string& path);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  void raw(const std::string& name, const void* data, std::size_t bytes);
  template <class T>
  void value(const std::string& name, const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(name, &v, sizeof v);
  }
  /// A std::vector or std::deque of trivially copyable elements.
  template <class C>
  void sequence(const std::string& name, const C& c) {
    static_assert(std::is_trivially_copyable_v<typename C::value_type>);
    const std::vector<typename C::value_type> v(c.begin(), c.end());
    raw(name, v.data(), v.size() * sizeof(typename C::value_type));
  }
  void text(const std::string& name, const std::string& s) { raw(name, s.data(), s.size()); }
  /// A contiguous Kokkos view of any memory space (unallocated views: 0 bytes).
  template <class V>
  void view(const std::string& name, const V& v) {
    auto h = Kokkos::create_mirror_view(v);
    Kokkos::deep_copy(h, v);
    raw(name, h.data(), h.span() * sizeof(typename V::value_type));
  }
  /// Writes "end" with the checksum, flushes and fsyncs; throws on any write error.
  void finish();
  std::uint64_t bytesWritten() const { return bytes_; }

 private:
  void put(const void* data, std::size_t bytes);
  std::string path_;
  std::FILE* f_ = nullptr;
  std::uint64_t hash_ = kFnvOffset, bytes_ = 0;
};

class CheckpointReader {
 public:
  static constexpr bool loading = true;
  /// Opens `path` and checks the magic; throws std::runtime_error if it is not a checkpoint.
  explicit CheckpointReader(const std::string& path);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  /// Reads the next section into data; throws unless it is called `name` with `bytes` bytes.
  void raw(const std::string& name, void* data, std::size_t bytes);
  template <class T>
  void value(const std::string& name, T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(name, &v, sizeof v);
  }
  template <class C>
  void sequence(const std::string& name, C& c) {
    using E = typename C::value_type;
    static_assert(std::is_trivially_copyable_v<E>);
    std::vector<E> v(nextBytes(name) / sizeof(E));
    raw(name, v.data(), v.size() * sizeof(E));
    c = C(v.begin(), v.end());
  }
  void text(const std::string& name, std::string& s) {
    s.resize(nextBytes(name));
    raw(name, s.data(), s.size());
  }
  template <class V>
  void view(const std::string& name, const V& v) {
    auto h = Kokkos::create_mirror_view(v);
    raw(name, h.data(), h.span() * sizeof(typename V::value_type));
    Kokkos::deep_copy(v, h);
  }
  /// Data bytes of the next section, which must be called `name`.
  std::size_t nextBytes(const std::string& name);

  /// Reads the whole file and checks its checksum; returns "" if it is complete and intact,
  /// else what is wrong. Does not throw.
  static std::string verify(const std::string& path);
  /// The "header" section's text of a checkpoint (first section).
  static std::string headerText(const std::string& path);
  struct Section {
    std::string name;
    std::uint64_t bytes = 0, hash = 0;  ///< data bytes and their fnv1a
  };
  /// Every section of an intact checkpoint, in order (throws if damaged).
  static std::vector<Section> sections(const std::string& path);

 private:
  bool readName(std::string& name, std::uint64_t& bytes);
  std::string path_;
  std::FILE* f_ = nullptr;
  bool havePending_ = false;
  std::string pendingName_;
  std::uint64_t pendingBytes_ = 0;
};

}  // namespace wingbeat
