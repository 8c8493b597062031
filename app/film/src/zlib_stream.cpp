#include "zlib_stream.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace fpas::app {

namespace {

constexpr std::size_t kChunkBytes = 1 << 16;
/// Deflate's densest code: a 258-byte match in 2 bits.
constexpr std::uint64_t kMaxInflatedPerByte = 1032;
/// What inflate may hold back between calls (the rest of a match).
constexpr std::uint64_t kInflatePendingBytes = 1024;

}  // namespace

DeflateWriter::DeflateWriter(std::ostream& out, int level) : out_(out), buffer_(kChunkBytes) {
  if (deflateInit(&z_, level) != Z_OK) throw std::runtime_error("zlib: deflateInit failed");
}

DeflateWriter::~DeflateWriter() { deflateEnd(&z_); }

std::uint64_t DeflateWriter::Write(const std::string& bytes, bool finish) {
  // zlib reads but never writes through next_in.
  z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z_.avail_in = static_cast<uInt>(bytes.size());
  std::uint64_t written = 0;
  int rc = Z_OK;
  do {
    z_.next_out = buffer_.data();
    z_.avail_out = static_cast<uInt>(buffer_.size());
    rc = deflate(&z_, finish ? Z_FINISH : Z_NO_FLUSH);
    if (rc == Z_STREAM_ERROR) throw std::runtime_error("zlib: deflate failed");
    const std::size_t produced = buffer_.size() - z_.avail_out;
    out_.write(reinterpret_cast<const char*>(buffer_.data()), static_cast<std::streamsize>(produced));
    written += produced;
  } while (z_.avail_out == 0 || (finish && rc != Z_STREAM_END));
  return written;
}

InflateReader::InflateReader(std::istream& in, std::uint64_t compressed_bytes)
    : in_(in), file_left_(compressed_bytes), in_buf_(kChunkBytes), out_buf_(kChunkBytes) {
  if (inflateInit(&z_) != Z_OK) throw std::runtime_error("zlib: inflateInit failed");
}

InflateReader::~InflateReader() { inflateEnd(&z_); }

void InflateReader::Read(void* data, std::size_t n) {
  auto* out = static_cast<std::uint8_t*>(data);
  while (n > 0) {
    if (out_pos_ == out_end_) Fill();
    const std::size_t k = std::min(n, out_end_ - out_pos_);
    std::memcpy(out, out_buf_.data() + out_pos_, k);
    out_pos_ += k;
    out += k;
    n -= k;
  }
}

std::uint64_t InflateReader::MaxBytesLeft() const {
  const std::uint64_t buffered = out_end_ - out_pos_;
  if (stream_ended_) return buffered;
  return buffered + kInflatePendingBytes + kMaxInflatedPerByte * (z_.avail_in + file_left_);
}

void InflateReader::ExpectEnd() {
  if (out_pos_ != out_end_) throw FormatError("is corrupt: data after the end record");
  while (!stream_ended_) {
    if (Inflate() > 0) throw FormatError("is corrupt: data after the end record");
  }
  if (z_.avail_in != 0 || in_.peek() != std::char_traits<char>::eof()) throw FormatError("is corrupt: bytes after the end of the log");
}

void InflateReader::Fill() {
  out_pos_ = out_end_ = 0;
  while (out_end_ == 0) {
    if (stream_ended_) throw FormatError("is corrupt: the compressed data ends before the end record");
    out_end_ = Inflate();
  }
}

/// One inflate call; returns the bytes produced into out_buf_.
std::size_t InflateReader::Inflate() {
  if (z_.avail_in == 0) {
    in_.read(reinterpret_cast<char*>(in_buf_.data()), static_cast<std::streamsize>(in_buf_.size()));
    z_.next_in = in_buf_.data();
    z_.avail_in = static_cast<uInt>(in_.gcount());
    file_left_ -= std::min<std::uint64_t>(file_left_, z_.avail_in);
    if (z_.avail_in == 0) throw FormatError("is truncated (the file ends before the end record)");
  }
  z_.next_out = out_buf_.data();
  z_.avail_out = static_cast<uInt>(out_buf_.size());
  const int rc = inflate(&z_, Z_NO_FLUSH);
  if (rc == Z_STREAM_END) {
    stream_ended_ = true;
  } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
    throw FormatError(std::string("is corrupt (zlib: ") + (z_.msg != nullptr ? z_.msg : "bad data") + ")");
  }
  return out_buf_.size() - z_.avail_out;
}

}  // namespace fpas::app
