// Fuzz target: the episode log reader (app::EpisodeLogReader, what `fpas render` opens), every
// frame read. A compressed stream rarely survives a mutation, so the first byte picks the mode:
// even, the rest is the file as it is; odd, the rest is the uncompressed record stream and the
// target writes the signature, the version and the rest through zlib (the decoder's records are
// fuzzed that way, the signature and the zlib layer the other way).

#include <cstdint>
#include <cstring>
#include <string>

#include <zlib.h>

#include "fpas/app/film/episode_log.h"
#include "fpas/common/error.h"
#include "fuzz_support.h"

namespace {

std::string Wrapped(std::string_view records) {
  std::string file("FPASLOG\0", 8);
  const std::uint32_t version = fpas::app::kEpisodeLogVersion;  // little-endian on every target we build
  file.append(reinterpret_cast<const char*>(&version), sizeof version);
  uLongf bound = compressBound(static_cast<uLong>(records.size()));
  std::string packed(bound, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &bound, reinterpret_cast<const Bytef*>(records.data()),
                static_cast<uLong>(records.size()), 1) != Z_OK) {
    return file;
  }
  packed.resize(bound);
  return file + packed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view rest = fpas::fuzz::Bytes(data + 1, size - 1);
  const auto path = fpas::fuzz::WriteScratch("episode.fpaslog", (data[0] & 1) != 0 ? std::string_view(Wrapped(rest)) : rest);
  try {
    fpas::app::EpisodeLogReader reader(path);
    fpas::app::FrameState frame;
    while (reader.Next(&frame)) {
    }
  } catch (const fpas::InputError&) {
  }
  return 0;
}
