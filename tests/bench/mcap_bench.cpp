// Cost of McapWriter::write() per message (chunk closing, compression and the write to the page
// cache included) and the file bytes per message, for each compression and two message sizes. The
// payload is what a recording holds: doubles of slowly changing signals (a CDR header, then
// `doubles` values of sines at their own frequencies), one channel per 8 signals' group.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "runtime/log/mcap_writer.h"

namespace {

using vmsim::McapWriter;

void BM_McapWrite(benchmark::State& state) {
  const auto compression = static_cast<McapWriter::Compression>(state.range(0));
  const auto doubles = static_cast<std::size_t>(state.range(1));
  const auto dir =
      std::filesystem::temp_directory_path() / ("vmsim_mcap_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bench.mcap").string();
  McapWriter w;
  McapWriter::Options o;
  o.compression = compression;
  w.open(path, o);
  const auto schema = w.add_schema("vmsim_msgs/msg/Signals", "ros2msg", "float64[] values");
  std::vector<std::uint16_t> channels;
  for (int c = 0; c < 8; ++c)
    channels.push_back(w.add_channel(schema, "/signals" + std::to_string(c), "cdr"));
  // 4096 messages' payloads made beforehand: the loop measures write() alone.
  constexpr std::size_t kPayloads = 4096;
  const std::size_t size = 4 + 4 + 8 * doubles;
  std::vector<std::byte> payloads(kPayloads * size);
  const unsigned char cdr_header[4] = {0x00, 0x01, 0x00, 0x00};  // CDR little-endian
  const auto count = static_cast<std::uint32_t>(doubles);
  for (std::size_t m = 0; m < kPayloads; ++m) {
    std::byte* p = payloads.data() + m * size;
    std::memcpy(p, cdr_header, 4);
    std::memcpy(p + 4, &count, 4);
    const double t = static_cast<double>(m) * 1e-3;  // 1 kHz
    for (std::size_t k = 0; k < doubles; ++k) {
      const double v = std::sin(t * (0.5 + static_cast<double>(k)));
      std::memcpy(p + 8 + 8 * k, &v, 8);
    }
  }
  std::uint64_t i = 0;
  for (auto _ : state) {
    const std::span<const std::byte> payload(payloads.data() + (i % kPayloads) * size, size);
    w.write(channels[i % channels.size()], i * 1'000'000, i * 1'000'000, payload);
    ++i;
  }
  w.close();
  const auto bytes = std::filesystem::file_size(path);
  state.counters["file_B_per_msg"] = static_cast<double>(bytes) / static_cast<double>(i);
  state.counters["payload_B"] = static_cast<double>(size);
  state.SetItemsProcessed(static_cast<std::int64_t>(i));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_McapWrite)
    ->ArgNames({"compression", "doubles"})
    ->ArgsProduct({{static_cast<int>(McapWriter::Compression::kNone),
                    static_cast<int>(McapWriter::Compression::kZstd),
                    static_cast<int>(McapWriter::Compression::kLz4)},
                   {8, 64}});

}  // namespace

BENCHMARK_MAIN();
