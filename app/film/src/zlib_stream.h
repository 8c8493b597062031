#pragma once
// zlib streams over files, for the episode log: a deflate writer fed in pieces (so memory stays at
// zlib's window, whatever the run's length) and an inflate reader that is a checked ByteSource.
// Private to the film room.

#include <zlib.h>

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "byte_codec.h"

namespace fpas::app {

class DeflateWriter {
 public:
  /// Compresses into `out` (borrowed) at zlib `level`.
  DeflateWriter(std::ostream& out, int level);
  ~DeflateWriter();
  DeflateWriter(const DeflateWriter&) = delete;
  DeflateWriter& operator=(const DeflateWriter&) = delete;

  /// Compresses `bytes` (finish: and ends the stream); returns the compressed bytes written. The
  /// caller checks the stream's state.
  std::uint64_t Write(const std::string& bytes, bool finish);

 private:
  z_stream z_{};
  std::ostream& out_;
  std::vector<std::uint8_t> buffer_;
};

class InflateReader final : public ByteSource {
 public:
  /// Decompresses from `in` (borrowed), of which `compressed_bytes` are left.
  InflateReader(std::istream& in, std::uint64_t compressed_bytes);
  ~InflateReader() override;
  InflateReader(const InflateReader&) = delete;
  InflateReader& operator=(const InflateReader&) = delete;

  void Read(void* data, std::size_t n) override;
  /// What is buffered plus the most the compressed bytes left can inflate to (deflate's limit is
  /// 1032 output bytes per input byte).
  std::uint64_t MaxBytesLeft() const override;
  /// The zlib stream (with its checksum) must end here, and the file with it.
  void ExpectEnd();

 private:
  void Fill();
  std::size_t Inflate();

  std::istream& in_;
  std::uint64_t file_left_;
  z_stream z_{};
  std::vector<std::uint8_t> in_buf_;
  std::vector<std::uint8_t> out_buf_;
  std::size_t out_pos_ = 0;
  std::size_t out_end_ = 0;
  bool stream_ended_ = false;
};

}  // namespace fpas::app
