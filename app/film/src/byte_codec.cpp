#include "byte_codec.h"

#include <cmath>

namespace fpas::app {

std::uint64_t ZigzagEncode(std::int64_t v) { return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63); }

std::int64_t ZigzagDecode(std::uint64_t v) { return static_cast<std::int64_t>(v >> 1) ^ -static_cast<std::int64_t>(v & 1); }

void ByteWriter::Varint(std::uint64_t v) {
  while (v >= 0x80) {
    out_.push_back(static_cast<char>((v & 0x7f) | 0x80));
    v >>= 7;
  }
  out_.push_back(static_cast<char>(v));
}

void ByteWriter::String(const std::string& s) {
  Varint(s.size());
  out_.append(s);
}

void ByteWriter::Vec3f(const Eigen::Vector3f& v) {
  for (int k = 0; k < 3; ++k) F32(v[k]);
}

std::uint64_t ByteReader::Varint() {
  std::uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    const std::uint8_t byte = U8();
    v |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
    if ((byte & 0x80) == 0) return v;
  }
  throw FormatError("is corrupt: an over-long number");
}

std::int64_t ByteReader::Zigzag(std::int64_t limit, const char* what) {
  const std::int64_t v = Zigzag();
  if (v < -limit || v > limit) throw FormatError(std::string("is corrupt: ") + what + " " + std::to_string(v) + " out of range");
  return v;
}

float ByteReader::FiniteF32(const char* what) {
  const float v = F32();
  if (!std::isfinite(v)) throw FormatError(std::string("is corrupt: a non-finite ") + what);
  return v;
}

double ByteReader::FiniteF64(const char* what) {
  const double v = F64();
  if (!std::isfinite(v)) throw FormatError(std::string("is corrupt: a non-finite ") + what);
  return v;
}

Eigen::Vector3f ByteReader::FiniteVec3f(const char* what) {
  Eigen::Vector3f v;
  for (int k = 0; k < 3; ++k) v[k] = FiniteF32(what);
  return v;
}

std::uint64_t ByteReader::Bounded(std::uint64_t n, std::uint64_t limit, const char* what) const {
  if (n > limit) {
    throw FormatError(std::string("is corrupt: ") + what + " of " + std::to_string(n) + " entries (at most " + std::to_string(limit) + ")");
  }
  if (n > in_.MaxBytesLeft()) {
    throw FormatError(std::string("is corrupt: ") + what + " of " + std::to_string(n) + " entries in what is left of the file");
  }
  return n;
}

std::string ByteReader::String(std::uint64_t limit) {
  std::string s(Count(limit, "a string"), '\0');
  in_.Read(s.data(), s.size());
  return s;
}

}  // namespace fpas::app
