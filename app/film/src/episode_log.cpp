// The episode log's files: the writer (FILE.partial, renamed when finished) and the reader (one
// checking pass, then the frames). The bytes are episode_log_format.h's; zlib is zlib_stream.h's.

#include "fpas/app/film/episode_log.h"

#include <system_error>

#include "episode_log_format.h"
#include "fpas/common/error.h"
#include "fpas/common/input_file.h"
#include "fpas/common/output_file.h"
#include "fpas/common/stopwatch.h"
#include "zlib_stream.h"

namespace fpas::app {

namespace {

/// zlib level 3: on forest-small level 6 writes 8 % less (2.58 vs 2.79 MB) in twice the time,
/// level 1 5 % more in about the same time.
constexpr int kCompressionLevel = 3;
constexpr std::uint64_t kPrefixBytes = kEpisodeLogMagic.size() + sizeof kEpisodeLogVersion;

}  // namespace

// ---- Writer ------------------------------------------------------------------------------------

EpisodeLogWriter::EpisodeLogWriter(const std::filesystem::path& file, const EpisodeLogHeader& header)
    : file_(file), partial_(std::filesystem::path(file) += ".partial"), header_(header) {
  ByteWriter w(pending_);
  EncodeHeader(w, header_);  // a bad header throws before the file exists
  CheckOutputFile(file_, "episode log");
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    RemovePartialFile(file_);
    throw InputError("cannot write episode log '" + partial_.string() + "'");
  }
  try {  // a constructor that throws runs no destructor: remove the partial file here
    deflater_ = std::make_unique<DeflateWriter>(out_, kCompressionLevel);
    out_.write(kEpisodeLogMagic.data(), kEpisodeLogMagic.size());
    out_.write(reinterpret_cast<const char*>(&kEpisodeLogVersion), sizeof kEpisodeLogVersion);
    compressed_bytes_ = kPrefixBytes;
    Emit(false);
  } catch (...) {
    out_.close();
    RemovePartialFile(file_);
    throw;
  }
}

EpisodeLogWriter::~EpisodeLogWriter() {
  if (finished_) return;
  out_.close();
  RemovePartialFile(file_);
}

void EpisodeLogWriter::Consume(const FrameState& frame) {
  const Stopwatch timer;
  ByteWriter w(pending_);
  EncodeFrame(w, header_, frames_, previous_, frame);
  Emit(false);
  previous_ = frame;
  ++frames_;
  write_s_ += timer.ElapsedSeconds();
}

void EpisodeLogWriter::Emit(bool finish) {
  raw_bytes_ += pending_.size();
  compressed_bytes_ += deflater_->Write(pending_, finish);
  pending_.clear();
  if (!out_) throw InputError("failed writing episode log '" + partial_.string() + "' (disk full?)");
}

void EpisodeLogWriter::Finish() {
  if (finished_) return;
  ByteWriter w(pending_);
  w.U8(kEndRecord);
  w.Varint(static_cast<std::uint64_t>(frames_));
  Emit(true);
  out_.close();
  if (!out_) throw InputError("failed writing episode log '" + partial_.string() + "'");
  finished_ = true;  // the partial file is committed or removed below, never left
  CommitPartialFile(file_, "episode log");
}

// ---- Reader ------------------------------------------------------------------------------------

/// One pass over the file: its prefix checked, then the records decoded in order.
struct EpisodeLogReader::Decoder {
  std::ifstream file;
  std::unique_ptr<InflateReader> in;
  std::unique_ptr<ByteReader> r;
  EpisodeLogHeader header;
  std::unique_ptr<FrameDecoder> frames;
  FrameState previous;

  explicit Decoder(const std::filesystem::path& path) : file(path, std::ios::binary) {
    if (!file) throw InputError("cannot read episode log '" + path.string() + "'");
    std::array<char, 8> magic{};
    std::uint32_t version = 0;
    file.read(magic.data(), magic.size());
    if (file.gcount() != static_cast<std::streamsize>(magic.size()) || magic != kEpisodeLogMagic) {
      throw InputError("'" + path.string() + "' is not an fpas episode log (no FPASLOG signature)");
    }
    file.read(reinterpret_cast<char*>(&version), sizeof version);
    if (file.gcount() != static_cast<std::streamsize>(sizeof version)) throw InputError("episode log '" + path.string() + "' is truncated");
    if (version != kEpisodeLogVersion) {
      throw InputError("episode log '" + path.string() + "' has format version " + std::to_string(version) + "; this fpas reads version " +
                       std::to_string(kEpisodeLogVersion));
    }
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    in = std::make_unique<InflateReader>(file, error || size < kPrefixBytes ? 0 : size - kPrefixBytes);
    r = std::make_unique<ByteReader>(*in);
    header = DecodeHeader(*r);
    frames = std::make_unique<FrameDecoder>(header);
  }

  bool Next(FrameState* out) {
    const std::uint8_t tag = r->U8();
    if (tag == kEndRecord) {
      const std::uint64_t count = r->Varint();
      if (count != static_cast<std::uint64_t>(frames->frames())) {
        throw FormatError("is corrupt: the end record counts " + std::to_string(count) + " frames, the log holds " +
                          std::to_string(frames->frames()));
      }
      in->ExpectEnd();
      return false;
    }
    if (tag != kFrameRecord) throw FormatError("is corrupt: unknown record type " + std::to_string(tag));
    previous = frames->Decode(*r, previous);
    *out = previous;
    return true;
  }
};

EpisodeLogReader::EpisodeLogReader(const std::filesystem::path& file) : file_(file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) {
    throw InputError("episode log '" + file.string() + "' does not exist (fpas run --out DIR records it unless --no-record)");
  }
  CheckInputFile(file, "episode log");  // a fifo or a folder of that name
  std::int64_t frames_read = 0;
  try {
    // One full pass to check the whole file, so rendering never stops half-way on a bad byte.
    Decoder check(file);
    FrameState frame;
    while (check.Next(&frame)) ++frames_read;
    header_ = check.header;
    frame_count_ = frames_read;
    decoder_ = std::make_unique<Decoder>(file);
  } catch (const FormatError& e) {
    throw InputError("episode log '" + file.string() + "' " + e.what() + " (after " + std::to_string(frames_read) + " frames)");
  }
}

EpisodeLogReader::~EpisodeLogReader() = default;

bool EpisodeLogReader::Next(FrameState* frame) {
  try {
    return decoder_->Next(frame);
  } catch (const FormatError& e) {  // the file changed since it was checked
    throw InputError("episode log '" + file_.string() + "' " + e.what());
  }
}

}  // namespace fpas::app
