// The MCAP writer: file layout (magic, records, data end CRC, summary and footer), chunking, the
// `.part` file until close(), errors naming the file, and no allocation in write() once warm.
// tests/log/mcap_reader_test.mjs reads its files with an independent reader.
#include "runtime/log/mcap_writer.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>
#include <zlib.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/alloc_counter.h"

namespace vmsim {

// Test names and failure messages show the compression by name.
void PrintTo(McapWriter::Compression c, std::ostream* os) {
  *os << (c == McapWriter::Compression::kZstd ? "zstd" : c == McapWriter::Compression::kLz4 ? "lz4" : "none");
}

namespace {

namespace fs = std::filesystem;
using Compression = McapWriter::Compression;

fs::path temp_dir() {
  auto d = fs::temp_directory_path() / ("vmsim_mcap_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::vector<unsigned char> slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::uint64_t le(const std::vector<unsigned char>& b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | b.at(at + static_cast<std::size_t>(i));
  return v;
}

const unsigned char kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// The records of the data section in order (opcode, offset), from after the magic up to and
// including the data end record; stops at the end of the bytes or a cut record.
std::vector<std::pair<int, std::size_t>> data_records(const std::vector<unsigned char>& b) {
  std::vector<std::pair<int, std::size_t>> out;
  std::size_t at = 8;
  while (at + 9 <= b.size()) {
    const std::uint64_t len = le(b, at + 1, 8);
    if (at + 9 + len > b.size()) break;
    out.emplace_back(b[at], at);
    if (b[at] == 0x0f) break;
    at += 9 + len;
  }
  return out;
}

std::vector<std::byte> payload(std::size_t n, unsigned seed) {
  std::vector<std::byte> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::byte>((seed * 31 + i) & 0xff);
  return p;
}

struct Written {
  std::uint64_t messages = 0, chunks = 0;
};

// Three schemas, four channels, `messages` messages of 20..83 bytes, close_chunk() every 300.
Written write_sample(McapWriter& w, const std::string& path, Compression c, int messages) {
  McapWriter::Options o;
  o.compression = c;
  o.chunk_bytes = 16 * 1024;
  w.open(path, o);
  const auto a = w.add_schema("vmsim_msgs/msg/A", "ros2msg", "float64 x");
  const auto b = w.add_schema("vmsim_msgs/msg/B", "ros2msg", "float64[] y");
  const auto s = w.add_schema("vmsim_msgs/msg/S", "ros2msg", "string s");
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2);
  EXPECT_EQ(s, 3);
  EXPECT_EQ(w.add_channel(a, "/a", "cdr"), 0);
  EXPECT_EQ(w.add_channel(b, "/b", "cdr", {{"qos", "reliable"}}), 1);
  EXPECT_EQ(w.add_channel(s, "/s", "cdr"), 2);
  EXPECT_EQ(w.add_channel(a, "/a2", "cdr"), 3);
  for (int i = 0; i < messages; ++i) {
    const auto p = payload(20 + static_cast<std::size_t>(i % 64), static_cast<unsigned>(i));
    const std::uint64_t t = 5'000'000'000ull + static_cast<std::uint64_t>(i) * 1'000'000;
    w.write(static_cast<std::uint16_t>(i % 4), t, t, p);
    if ((i + 1) % 300 == 0) w.close_chunk();
  }
  return {w.messages(), w.chunks_on_disk()};
}

std::string compression_test_name(const ::testing::TestParamInfo<Compression>& p) {
  return p.param == Compression::kZstd ? "zstd" : p.param == Compression::kLz4 ? "lz4" : "none";
}

class McapWriterAll : public ::testing::TestWithParam<Compression> {};

TEST_P(McapWriterAll, WritesChunksAndASummaryAndRenamesOnClose) {
  const auto dir = temp_dir();
  const auto path = (dir / "sample.mcap").string();
  McapWriter w;
  const Written n = write_sample(w, path, GetParam(), 3000);
  EXPECT_TRUE(fs::exists(path + ".part"));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(n.messages, 3000u);
  EXPECT_GE(n.chunks, 10u) << "close_chunk() every 300 messages";
  EXPECT_LE(w.messages() - w.messages_on_disk(), 300u);
  w.close();
  EXPECT_FALSE(w.is_open());
  EXPECT_FALSE(w.failed());
  EXPECT_EQ(w.messages_on_disk(), 3000u);
  EXPECT_FALSE(fs::exists(path + ".part"));
  const auto b = slurp(path);
  ASSERT_GT(b.size(), 100u);
  EXPECT_EQ(std::memcmp(b.data(), kMagic, 8), 0);
  EXPECT_EQ(std::memcmp(b.data() + b.size() - 8, kMagic, 8), 0);

  // The data section: header, 3 schemas, 4 channels, then chunks each followed by its message indexes.
  const auto recs = data_records(b);
  ASSERT_GE(recs.size(), 9u);
  EXPECT_EQ(recs[0].first, 0x01);
  for (int i = 1; i <= 3; ++i) EXPECT_EQ(recs[static_cast<std::size_t>(i)].first, 0x03);
  for (int i = 4; i <= 7; ++i) EXPECT_EQ(recs[static_cast<std::size_t>(i)].first, 0x04);
  std::uint64_t chunks = 0;
  std::string compression;
  for (std::size_t i = 8; i < recs.size(); ++i) {
    if (recs[i].first == 0x06) {
      ++chunks;
      EXPECT_EQ(recs[i + 1].first, 0x07) << "message indexes follow each chunk";
      const std::size_t at = recs[i].second;
      const std::size_t clen = le(b, at + 37, 4);
      compression.assign(reinterpret_cast<const char*>(b.data() + at + 41), clen);
      if (GetParam() == Compression::kNone) {  // the records as written: check their CRC here
        const std::size_t size = le(b, at + 41 + clen, 8);
        EXPECT_EQ(size, le(b, at + 25, 8));
        EXPECT_EQ(crc32_z(0, b.data() + at + 49 + clen, size), le(b, at + 33, 4));
      }
    } else {
      EXPECT_TRUE(recs[i].first == 0x07 || recs[i].first == 0x0f) << "record " << i << ": " << recs[i].first;
    }
  }
  EXPECT_EQ(chunks, w.chunks_on_disk());
  EXPECT_EQ(compression, GetParam() == Compression::kZstd  ? "zstd"
                         : GetParam() == Compression::kLz4 ? "lz4"
                                                           : "");
  // Data end: the CRC of every byte before it.
  ASSERT_EQ(recs.back().first, 0x0f);
  const std::size_t data_end = recs.back().second;
  EXPECT_EQ(crc32_z(0, b.data(), data_end), le(b, data_end + 9, 4));
  // Footer: summary start right after the data end; the summary CRC.
  const std::size_t footer = b.size() - 8 - 29;
  ASSERT_EQ(b[footer], 0x02);
  const std::uint64_t summary_start = le(b, footer + 9, 8);
  EXPECT_EQ(summary_start, data_end + 13);
  EXPECT_GT(le(b, footer + 17, 8), summary_start);
  EXPECT_EQ(crc32_z(0, b.data() + summary_start, footer + 25 - summary_start), le(b, footer + 25, 4));
  EXPECT_EQ(b[summary_start], 0x03) << "the summary starts with the schemas";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapWriterAll,
                         ::testing::Values(Compression::kZstd, Compression::kLz4, Compression::kNone),
                         compression_test_name);

TEST(McapWriter, ChunksCloseAtTheirSizeAndOnRequest) {
  const auto dir = temp_dir();
  const auto path = (dir / "chunks.mcap").string();
  McapWriter w;
  McapWriter::Options o;
  o.compression = Compression::kNone;
  o.chunk_bytes = 1000;
  w.open(path, o);
  const auto ch = w.add_channel(0, "/raw", "cdr");  // no schema
  const auto p = payload(69, 1);                    // a 100-byte message record
  for (int i = 0; i < 9; ++i) w.write(ch, 10, 10, p);
  EXPECT_EQ(w.chunks_on_disk(), 0u);
  EXPECT_EQ(w.messages_on_disk(), 0u);
  w.write(ch, 11, 11, p);  // 1000 bytes: the chunk is full
  EXPECT_EQ(w.chunks_on_disk(), 1u);
  EXPECT_EQ(w.messages_on_disk(), 10u);
  w.write(ch, 12, 12, p);
  w.close_chunk();
  EXPECT_EQ(w.chunks_on_disk(), 2u);
  w.close_chunk();  // nothing open: no empty chunk
  EXPECT_EQ(w.chunks_on_disk(), 2u);
  const auto big = payload(5000, 2);  // bigger than a chunk: a chunk of its own
  w.write(ch, 13, 13, p);
  w.write(ch, 14, 14, big);
  EXPECT_EQ(w.chunks_on_disk(), 4u);
  EXPECT_EQ(w.messages_on_disk(), 13u);
  w.write(ch, 15, 15, p);
  EXPECT_EQ(w.messages(), 14u);
  w.close();
  EXPECT_EQ(w.chunks_on_disk(), 5u);
  EXPECT_EQ(w.messages_on_disk(), 14u);
  fs::remove_all(dir);
}

TEST(McapWriter, WithoutCloseThePartFileHoldsWholeChunks) {
  const auto dir = temp_dir();
  const auto path = (dir / "crash.mcap").string();
  std::uint64_t on_disk = 0;
  {
    McapWriter w;
    write_sample(w, path, Compression::kZstd, 1000);
    on_disk = w.messages_on_disk();
    EXPECT_LT(on_disk, 1000u);
  }  // destroyed as after a failure: the open chunk is written, the file keeps its .part name
  EXPECT_FALSE(fs::exists(path));
  const auto b = slurp(path + ".part");
  const auto recs = data_records(b);
  ASSERT_FALSE(recs.empty());
  EXPECT_NE(recs.back().first, 0x0f) << "no data end: not a finished file";
  // The last record is the last chunk's last message index, and it ends the file.
  const std::size_t last = recs.back().second;
  EXPECT_EQ(recs.back().first, 0x07);
  EXPECT_EQ(last + 9 + le(b, last + 1, 8), b.size());
  fs::remove_all(dir);
}

TEST(McapWriter, OpenFailureNamesTheFileAndFolder) {
  McapWriter w;
  try {
    w.open("/nonexistent_vmsim_dir/run.mcap", {});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent_vmsim_dir/run.mcap.part"), std::string::npos) << what;
    EXPECT_NE(what.find("folder /nonexistent_vmsim_dir"), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
  EXPECT_FALSE(w.is_open());
}

TEST(McapWriter, AFullDeviceAtOpenNamesTheFile) {
  const auto dir = temp_dir();
  const auto path = (dir / "full.mcap").string();
  fs::create_symlink("/dev/full", path + ".part");  // every write: ENOSPC
  McapWriter w;
  try {
    w.open(path, {});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ".part"), std::string::npos) << what;
    EXPECT_NE(what.find("No space left on device"), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

// A write error in a chunk (the file-size limit standing in for a full disk): kept, later writes
// dropped, close() throws naming the file and leaves the `.part` file.
TEST(McapWriter, AWriteErrorIsKeptAndCloseThrowsNamingTheFile) {
  const auto dir = temp_dir();
  const auto path = (dir / "limit.mcap").string();
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 20000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  McapWriter w;
  McapWriter::Options o;
  o.compression = Compression::kNone;
  o.chunk_bytes = 4096;
  w.open(path, o);
  const auto ch = w.add_channel(0, "/raw", "cdr");
  const auto p = payload(100, 3);
  for (int i = 0; i < 1000 && !w.failed(); ++i) w.write(ch, 1, 1, p);
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  ASSERT_TRUE(w.failed());
  const std::uint64_t on_disk = w.messages_on_disk();
  EXPECT_GT(on_disk, 0u);
  EXPECT_LT(on_disk * 131, 20000u) << "only the chunks that reached the file count";
  w.write(ch, 2, 2, p);
  w.close_chunk();
  EXPECT_EQ(w.messages_on_disk(), on_disk);
  EXPECT_NE(w.error().find("write error on " + path + ".part (folder " + dir.string() + "): File too large"),
            std::string::npos)
      << w.error();
  EXPECT_THROW(w.close(), std::runtime_error);
  EXPECT_TRUE(fs::exists(path + ".part"));
  EXPECT_FALSE(fs::exists(path));
  fs::remove_all(dir);
}

TEST(McapWriter, ChannelsMustNameAnAddedSchema) {
  const auto dir = temp_dir();
  McapWriter w;
  w.open((dir / "schema.mcap").string(), {});
  EXPECT_THROW(w.add_channel(1, "/x", "cdr"), std::invalid_argument);
  EXPECT_EQ(w.add_schema("S", "ros2msg", ""), 1);
  EXPECT_EQ(w.add_channel(1, "/x", "cdr"), 0);
  w.close();
  fs::remove_all(dir);
}

class McapWriterAlloc : public ::testing::TestWithParam<Compression> {};

// The log writer's thread calls write() for every message: once its buffers have their size (at
// open) and the per-channel indexes have grown through a chunk, it allocates nothing, closing and
// compressing chunks included.
TEST_P(McapWriterAlloc, WriteDoesNotAllocateOnceWarm) {
  const auto dir = temp_dir();
  McapWriter w;
  McapWriter::Options o;
  o.compression = GetParam();
  o.chunk_bytes = 64 * 1024;
  w.open((dir / "alloc.mcap").string(), o);
  const auto s = w.add_schema("S", "ros2msg", "float64[] x");
  std::vector<std::uint16_t> ch;
  for (int c = 0; c < 6; ++c) ch.push_back(w.add_channel(s, "/c" + std::to_string(c), "cdr"));
  std::vector<std::vector<std::byte>> p;
  for (int k = 0; k < 16; ++k)
    p.push_back(payload(16 + static_cast<std::size_t>(k) * 13, static_cast<unsigned>(k)));
  std::uint64_t t = 0;
  auto burst = [&](int n) {
    for (int i = 0; i < n; ++i, t += 1000) {
      w.write(ch[static_cast<std::size_t>(i % 6)], t, t, p[static_cast<std::size_t>(i % 16)]);
      if (i % 997 == 996) w.close_chunk();
    }
  };
  burst(20000);  // warm-up: several chunks (the per-channel indexes grow, about 12 allocations)
  ASSERT_GE(w.chunks_on_disk(), 3u);
  const std::uint64_t chunks = w.chunks_on_disk();
  long allocations = 0;
  {
    test::Counting counting;
    burst(40000);
    allocations = counting.allocations();
  }
  EXPECT_GE(w.chunks_on_disk(), chunks + 10) << "the counted part closed and compressed chunks";
  EXPECT_EQ(allocations, 0) << "write() allocated";
  if (!test::counts_malloc()) GTEST_LOG_(INFO) << "malloc not counted (sanitizer build): operator new only";
  w.close();
  EXPECT_FALSE(w.failed());
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapWriterAlloc,
                         ::testing::Values(Compression::kZstd, Compression::kLz4, Compression::kNone),
                         compression_test_name);

}  // namespace
}  // namespace vmsim
