#pragma once
// The episode log's byte coding: little-endian fixed-size numbers, LEB128 varints (signed ones
// zigzag coded) and length-prefixed strings, written to a buffer and read back from any
// ByteSource with every read checked. Private to the film room.

#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace fpas::app {

static_assert(std::endian::native == std::endian::little, "the episode log stores numbers little-endian, as in memory");

/// Malformed input found while decoding (the message says what, e.g. "is corrupt: ..."); the
/// reader turns it into an InputError naming the file.
struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Bytes to decode, and an upper bound on how many are left (for refusing a count before
/// allocating for it).
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  /// Exactly n bytes, or FormatError.
  virtual void Read(void* data, std::size_t n) = 0;
  virtual std::uint64_t MaxBytesLeft() const = 0;
};

std::uint64_t ZigzagEncode(std::int64_t v);
std::int64_t ZigzagDecode(std::uint64_t v);

class ByteWriter {
 public:
  explicit ByteWriter(std::string& out) : out_(out) {}
  void U8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void Varint(std::uint64_t v);
  void Zigzag(std::int64_t v) { Varint(ZigzagEncode(v)); }
  void F32(float v) { Raw(v); }
  void F64(double v) { Raw(v); }
  void U64(std::uint64_t v) { Raw(v); }
  void String(const std::string& s);
  void Vec3f(const Eigen::Vector3f& v);

 private:
  template <class T>
  void Raw(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  std::string& out_;
};

class ByteReader {
 public:
  explicit ByteReader(ByteSource& in) : in_(in) {}
  std::uint8_t U8() { return Raw<std::uint8_t>(); }
  std::uint64_t Varint();
  std::int64_t Zigzag() { return ZigzagDecode(Varint()); }
  /// A zigzag number that must lie in [-limit, limit].
  std::int64_t Zigzag(std::int64_t limit, const char* what);
  float F32() { return Raw<float>(); }
  double F64() { return Raw<double>(); }
  std::uint64_t U64() { return Raw<std::uint64_t>(); }
  /// A finite float / double (non-finite values in a log are corruption, never data).
  float FiniteF32(const char* what);
  double FiniteF64(const char* what);
  Eigen::Vector3f FiniteVec3f(const char* what);
  /// The number of entries of a list: at most `limit`, and at most one per byte left in the
  /// source (every entry takes at least a byte), so a corrupt count fails before any allocation.
  std::uint64_t Count(std::uint64_t limit, const char* what) { return Bounded(Varint(), limit, what); }
  /// n, when a list of n entries passes Count's checks.
  std::uint64_t Bounded(std::uint64_t n, std::uint64_t limit, const char* what) const;
  std::string String(std::uint64_t limit);

 private:
  template <class T>
  T Raw() {
    T v;
    in_.Read(&v, sizeof v);
    return v;
  }
  ByteSource& in_;
};

}  // namespace fpas::app
