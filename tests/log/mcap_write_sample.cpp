// Writes an MCAP sample file with vmsim's writer for the reader tests (tests/log/mcap_reader_test.mjs):
//
//   mcap_write_sample OUT.mcap COMPRESSION MESSAGES CHUNK_BYTES [--close-every N] [--kill-after-chunks K]
//
// COMPRESSION is zstd, lz4 or none. Three schemas, five channels (/ch0 ... /ch4, channel c on schema
// 1 + c % 3, with metadata {"index": "c"}). Message i goes on channel i % 5 at log time
// 1e9 + i * 1e6 ns (publish time 1 ns later); its payload is the channel id and its sequence
// (uint32 little-endian each), then 8 + i % 37 bytes of (i + k) & 0xff. Before message MESSAGES / 2
// it adds schema 4 and channel 5 (/late) and writes 3 messages of one byte (0, 1, 2) there, at that
// message's log time (publish time 0). --close-every closes the chunk
// after every N messages; --kill-after-chunks ends the process with SIGKILL once K chunks are on
// disk, after printing "on disk: CHUNKS chunks, MESSAGES messages" (a crash of the recorder).
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "runtime/log/mcap_writer.h"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: mcap_write_sample OUT.mcap zstd|lz4|none MESSAGES CHUNK_BYTES [--close-every N] "
               "[--kill-after-chunks K]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) return usage();
  vmsim::McapWriter::Options options;
  const std::string compression = argv[2];
  if (compression == "zstd")
    options.compression = vmsim::McapWriter::Compression::kZstd;
  else if (compression == "lz4")
    options.compression = vmsim::McapWriter::Compression::kLz4;
  else if (compression == "none")
    options.compression = vmsim::McapWriter::Compression::kNone;
  else
    return usage();
  const long messages = std::atol(argv[3]);
  options.chunk_bytes = static_cast<std::size_t>(std::atol(argv[4]));
  long close_every = 0;
  long kill_after = 0;
  for (int i = 5; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--close-every") == 0)
      close_every = std::atol(argv[i + 1]);
    else if (std::strcmp(argv[i], "--kill-after-chunks") == 0)
      kill_after = std::atol(argv[i + 1]);
    else
      return usage();
  }
  try {
    vmsim::McapWriter w;
    w.open(argv[1], options);
    const char* names[] = {"vmsim_msgs/msg/A", "vmsim_msgs/msg/B", "vmsim_msgs/msg/C"};
    for (const char* n : names)
      w.add_schema(n, "ros2msg", std::string("uint32 channel\nuint32 sequence\n# ") + n);
    for (int c = 0; c < 5; ++c)
      w.add_channel(static_cast<std::uint16_t>(1 + c % 3), "/ch" + std::to_string(c), "cdr",
                    {{"index", std::to_string(c)}});
    std::vector<std::byte> payload;
    std::uint32_t sequence[5] = {};
    for (long i = 0; i < messages; ++i) {
      if (i == messages / 2) {  // a schema and a channel added while recording, then 3 messages
        const auto late =
            w.add_channel(w.add_schema("vmsim_msgs/msg/Late", "ros2msg", "uint8 k"), "/late", "cdr");
        for (std::uint8_t k = 0; k < 3; ++k) {
          const std::byte b[1] = {std::byte{k}};
          w.write(late, 1000000000ull + static_cast<std::uint64_t>(i) * 1000000ull, 0, b);
        }
      }
      const auto ch = static_cast<std::uint32_t>(i % 5);
      payload.assign(8 + 8 + static_cast<std::size_t>(i % 37), std::byte{0});
      std::memcpy(payload.data(), &ch, 4);  // little-endian host (x86-64)
      std::memcpy(payload.data() + 4, &sequence[ch], 4);
      for (std::size_t k = 8; k < payload.size(); ++k)
        payload[k] = static_cast<std::byte>((i + static_cast<long>(k)) & 0xff);
      ++sequence[ch];
      const std::uint64_t t = 1000000000ull + static_cast<std::uint64_t>(i) * 1000000ull;
      w.write(static_cast<std::uint16_t>(ch), t, t + 1, payload);
      if (close_every > 0 && (i + 1) % close_every == 0) w.close_chunk();
      if (kill_after > 0 && w.chunks_on_disk() >= static_cast<std::uint64_t>(kill_after)) {
        std::printf("on disk: %llu chunks, %llu messages\n",
                    static_cast<unsigned long long>(w.chunks_on_disk()),
                    static_cast<unsigned long long>(w.messages_on_disk()));
        std::fflush(stdout);
        std::raise(SIGKILL);
      }
    }
    w.close();
    if (w.failed()) {
      std::fprintf(stderr, "mcap_write_sample: %s\n", w.error().c_str());
      return 1;
    }
    std::printf("written: %llu chunks, %llu messages\n", static_cast<unsigned long long>(w.chunks_on_disk()),
                static_cast<unsigned long long>(w.messages_on_disk()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mcap_write_sample: %s\n", e.what());
    return 1;
  }
  return 0;
}
