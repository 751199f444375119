#include "runtime/log/mcap_writer.h"

#include "runtime/log/mcap_format.h"
#include "runtime/log/part_file.h"

#include <fcntl.h>
#include <unistd.h>

#define ZSTD_STATIC_LINKING_ONLY  // ZSTD_initStaticCCtx: a context that never allocates
#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace vmsim {
namespace {

using namespace mcap;                                 // the format's opcodes and magic
constexpr std::size_t kMessageFixed = 2 + 4 + 8 + 8;  // channel, sequence, log and publish time
constexpr std::size_t kMessageRecordMin = kRecordPrefix + kMessageFixed;
constexpr std::size_t kIndexRecordFixed = kRecordPrefix + 2 + 4;  // a message index without entries
constexpr std::size_t kReservedChunks = 4096;                     // chunk indexes before any growth

// Little-endian stores into memory that is known to be large enough (the chunk path).
template <class T>
std::byte* put(std::byte* p, T v) noexcept {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    p[i] = static_cast<std::byte>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xff);
  return p + sizeof(T);
}
std::byte* put_bytes(std::byte* p, const void* data, std::size_t n) noexcept {
  if (n) std::memcpy(p, data, n);
  return p + n;
}

// Serialization into a growing buffer (open, schemas, channels, the summary: not the chunk path).
class Builder {
 public:
  explicit Builder(std::vector<std::byte>& out) : out_(out) {}
  template <class T>
  void num(T v) {
    const std::size_t at = out_.size();
    out_.resize(at + sizeof(T));
    put(out_.data() + at, v);
  }
  void raw(const void* data, std::size_t n) {
    const std::size_t at = out_.size();
    out_.resize(at + n);
    put_bytes(out_.data() + at, data, n);
  }
  void str(std::string_view s) {
    num(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  /// Opens a record; returns where its length goes (end() fills it in).
  std::size_t begin(Op op) {
    num(static_cast<std::uint8_t>(op));
    const std::size_t at = out_.size();
    num(std::uint64_t{0});
    return at;
  }
  void end(std::size_t length_at) {
    put(out_.data() + length_at, static_cast<std::uint64_t>(out_.size() - length_at - 8));
  }
  /// Opens a uint32-length-prefixed field (a map or an array); end_field() fills the length in.
  std::size_t begin_field() {
    const std::size_t at = out_.size();
    num(std::uint32_t{0});
    return at;
  }
  void end_field(std::size_t at) { put(out_.data() + at, static_cast<std::uint32_t>(out_.size() - at - 4)); }
  std::size_t size() const { return out_.size(); }

 private:
  std::vector<std::byte>& out_;
};

std::string_view compression_name(McapWriter::Compression c) {
  switch (c) {
    case McapWriter::Compression::kZstd:
      return "zstd";
    case McapWriter::Compression::kLz4:
      return "lz4";
    case McapWriter::Compression::kNone:
      break;
  }
  return "";
}

// Room for `extra` more elements, doubling the capacity when it runs out.
template <class T>
void grow(std::vector<T>& v, std::size_t extra) {
  if (v.capacity() < v.size() + extra) v.reserve(std::max(2 * v.capacity(), v.size() + extra));
}

LZ4F_preferences_t lz4_preferences(std::size_t content_bytes) {
  LZ4F_preferences_t p{};
  p.frameInfo.blockMode = LZ4F_blockIndependent;
  p.frameInfo.contentSize = content_bytes;
  p.autoFlush = 1;
  return p;
}

}  // namespace

McapWriter::~McapWriter() {
  if (fd_ >= 0) {
    close_chunk();
    ::close(fd_);
  }
  if (lz4_) LZ4F_freeCompressionContext(static_cast<LZ4F_cctx*>(lz4_));
}

void McapWriter::open(const std::string& path, Options options) {
  if (fd_ >= 0) throw std::logic_error("McapWriter::open: " + path_ + " is still open");
  if (options.chunk_bytes == 0) throw std::invalid_argument("McapWriter::open: chunk_bytes must be positive");
  path_ = path;
  options_ = std::move(options);
  compression_name_ = compression_name(options_.compression);
  const std::size_t chunk = options_.chunk_bytes;

  // The compressors, with their working memory now: compressing allocates nothing.
  std::size_t bound = chunk;
  if (options_.compression == Compression::kZstd) {
    zstd_workspace_.assign(ZSTD_estimateCCtxSize(options_.zstd_level), std::byte{0});
    zstd_ = ZSTD_initStaticCCtx(zstd_workspace_.data(), zstd_workspace_.size());
    if (!zstd_) throw std::runtime_error("McapWriter::open: cannot set up zstd for " + path);
    bound = ZSTD_compressBound(chunk);
  } else if (options_.compression == Compression::kLz4) {
    if (!lz4_) {
      LZ4F_cctx* ctx = nullptr;
      if (LZ4F_isError(LZ4F_createCompressionContext(&ctx, LZ4F_VERSION)))
        throw std::runtime_error("McapWriter::open: cannot set up lz4 for " + path);
      lz4_ = ctx;
    }
    const LZ4F_preferences_t prefs = lz4_preferences(chunk);
    bound = LZ4F_HEADER_SIZE_MAX + LZ4F_compressBound(chunk, &prefs);
  }
  // The largest chunk record and message indexes of a full chunk: every message empty (one index
  // entry of 16 bytes per 31 bytes of records) on as many channels as there are messages.
  const std::size_t max_messages = chunk / kMessageRecordMin + 1;
  records_.assign(chunk, std::byte{0});
  out_.assign(kRecordPrefix + 8 + 8 + 8 + 4 + 4 + compression_name_.size() + 8 + bound +
                  max_messages * (kIndexRecordFixed + 16),
              std::byte{0});
  chunks_.clear();
  chunks_.reserve(kReservedChunks);
  index_offsets_.clear();
  index_offsets_.reserve(kReservedChunks * 16);
  schemas_.clear();
  channel_records_.clear();
  schema_count_ = 0;
  channels_.clear();
  chunk_channels_.clear();
  used_ = 0;
  chunk_start_ns_ = chunk_end_ns_ = chunk_messages_ = 0;
  offset_ = 0;
  data_crc_ = static_cast<std::uint32_t>(crc32_z(0, nullptr, 0));
  messages_ = messages_on_disk_ = 0;
  start_ns_ = end_ns_ = 0;
  errno_ = 0;

  const std::string part = part_path(path);
  fd_ = ::open(part.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(part_create_error(path, std::strerror(errno)));

  std::vector<std::byte> head;
  Builder b(head);
  b.raw(kMagic, sizeof kMagic);
  const std::size_t at = b.begin(kHeader);
  b.str(options_.profile);
  // The default library names vmsim's version too (for a reader's error messages and bug reports).
  b.str(options_.library == "vmsim" ? std::string("vmsim " VMSIM_VERSION) : options_.library);
  b.end(at);
  write_record_now(head);
  if (errno_ != 0) {
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(error());
  }
}

void McapWriter::note_error(int err) noexcept {
  if (errno_ == 0) errno_ = err != 0 ? err : EIO;
}

void McapWriter::write_out(const std::byte* data, std::size_t n) noexcept {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd_, data + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      note_error(w < 0 ? errno : EIO);
      return;
    }
    done += static_cast<std::size_t>(w);
  }
  data_crc_ = static_cast<std::uint32_t>(crc32_z(data_crc_, reinterpret_cast<const Bytef*>(data), n));
  offset_ += n;
}

void McapWriter::write_record_now(const std::vector<std::byte>& record) noexcept {
  if (fd_ < 0 || errno_ != 0) return;
  write_out(record.data(), record.size());
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding,
                                     std::string_view data) {
  if (fd_ < 0) throw std::logic_error("McapWriter::add_schema: no file open");
  if (schema_count_ == std::numeric_limits<std::uint16_t>::max())
    throw std::length_error("McapWriter::add_schema: more than 65535 schemas in " + path_);
  const auto id = static_cast<std::uint16_t>(schema_count_ + 1);
  std::vector<std::byte> rec;
  Builder b(rec);
  const std::size_t at = b.begin(kSchema);
  b.num(id);
  b.str(name);
  b.str(encoding);
  b.str(data);  // uint32 length-prefixed bytes: the same layout as a string
  b.end(at);
  write_record_now(rec);
  schemas_.insert(schemas_.end(), rec.begin(), rec.end());
  schema_count_ = id;
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic,
                                      std::string_view message_encoding, const Metadata& metadata) {
  if (fd_ < 0) throw std::logic_error("McapWriter::add_channel: no file open");
  if (schema_id > schema_count_)
    throw std::invalid_argument("McapWriter::add_channel: topic " + std::string(topic) + " names schema " +
                                std::to_string(schema_id) + ", not added to " + path_);
  if (channels_.size() > std::numeric_limits<std::uint16_t>::max())
    throw std::length_error("McapWriter::add_channel: more than 65536 channels in " + path_);
  const auto id = static_cast<std::uint16_t>(channels_.size());
  std::vector<std::byte> rec;
  Builder b(rec);
  const std::size_t at = b.begin(kChannel);
  b.num(id);
  b.num(schema_id);
  b.str(topic);
  b.str(message_encoding);
  const std::size_t map_at = b.begin_field();
  for (const auto& [key, value] : metadata) {
    b.str(key);
    b.str(value);
  }
  b.end_field(map_at);
  b.end(at);
  write_record_now(rec);
  channel_records_.insert(channel_records_.end(), rec.begin(), rec.end());
  Channel c;
  c.schema_id = schema_id;
  c.index.reserve(64);
  channels_.push_back(std::move(c));
  chunk_channels_.reserve(channels_.size());
  return id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                       std::span<const std::byte> data) noexcept {
  if (fd_ < 0 || errno_ != 0 || channel_id >= channels_.size()) return;
  const std::size_t n = kMessageRecordMin + data.size();
  if (used_ > 0 && used_ + n > options_.chunk_bytes) {
    close_chunk();
    if (errno_ != 0) return;
  }
  if (used_ + n > records_.size()) {
    // A message bigger than a chunk: the buffers grow (once per new largest message).
    try {
      records_.resize(used_ + n);
    } catch (...) {
      note_error(ENOMEM);
      return;
    }
  }
  Channel& c = channels_[channel_id];
  std::byte* p = records_.data() + used_;
  p = put(p, static_cast<std::uint8_t>(kMessage));
  p = put(p, static_cast<std::uint64_t>(kMessageFixed + data.size()));
  p = put(p, channel_id);
  p = put(p, c.sequence);
  p = put(p, log_time_ns);
  p = put(p, publish_time_ns);
  put_bytes(p, data.data(), data.size());
  try {
    if (c.index.empty()) chunk_channels_.push_back(channel_id);  // capacity: every channel
    c.index.push_back(log_time_ns);  // grows until the largest chunk's share of this channel
    c.index.push_back(used_);
  } catch (...) {
    note_error(ENOMEM);
    return;
  }
  if (chunk_messages_ == 0 || log_time_ns < chunk_start_ns_) chunk_start_ns_ = log_time_ns;
  if (chunk_messages_ == 0 || log_time_ns > chunk_end_ns_) chunk_end_ns_ = log_time_ns;
  ++chunk_messages_;
  ++c.sequence;
  ++c.count;
  ++messages_;
  used_ += n;
  if (used_ >= options_.chunk_bytes) close_chunk();
}

void McapWriter::close_chunk() noexcept {
  if (fd_ < 0 || errno_ != 0 || chunk_messages_ == 0) return;
  const std::size_t head = kRecordPrefix + 8 + 8 + 8 + 4 + 4 + compression_name_.size() + 8;
  std::size_t bound = used_;
  if (options_.compression == Compression::kZstd) {
    bound = ZSTD_compressBound(used_);
  } else if (options_.compression == Compression::kLz4) {
    const LZ4F_preferences_t prefs = lz4_preferences(used_);
    bound = LZ4F_HEADER_SIZE_MAX + LZ4F_compressBound(used_, &prefs);
  }
  std::size_t index_bytes = 0;
  for (const std::uint16_t ch : chunk_channels_)
    index_bytes += kIndexRecordFixed + 8 * channels_[ch].index.size();
  if (out_.size() < head + bound + index_bytes) {
    try {  // only after a message bigger than chunk_bytes
      out_.resize(head + bound + index_bytes);
    } catch (...) {
      note_error(ENOMEM);
      return;
    }
  }

  // The records, compressed right after the chunk's fixed fields.
  std::byte* const records_out = out_.data() + head;
  std::size_t compressed = used_;
  if (options_.compression == Compression::kZstd) {
    compressed = ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(zstd_), records_out, bound, records_.data(), used_,
                                   options_.zstd_level);
    if (ZSTD_isError(compressed)) compressed = 0;
  } else if (options_.compression == Compression::kLz4) {
    auto* ctx = static_cast<LZ4F_cctx*>(lz4_);
    const LZ4F_preferences_t prefs = lz4_preferences(used_);
    const std::size_t h = LZ4F_compressBegin(ctx, records_out, bound, &prefs);
    const std::size_t u = LZ4F_isError(h) ? h
                                          : LZ4F_compressUpdate(ctx, records_out + h, bound - h,
                                                                records_.data(), used_, nullptr);
    const std::size_t e =
        LZ4F_isError(u) ? u : LZ4F_compressEnd(ctx, records_out + h + u, bound - h - u, nullptr);
    compressed = LZ4F_isError(e) ? 0 : h + u + e;
  } else {
    std::memcpy(records_out, records_.data(), used_);
  }
  if (compressed == 0) {  // cannot happen with the bound's room; kept as the file's error
    note_error(EIO);
    return;
  }

  std::byte* p = out_.data();
  p = put(p, static_cast<std::uint8_t>(kChunk));
  p = put(p, static_cast<std::uint64_t>(head - kRecordPrefix + compressed));
  p = put(p, chunk_start_ns_);
  p = put(p, chunk_end_ns_);
  p = put(p, static_cast<std::uint64_t>(used_));
  p = put(p, static_cast<std::uint32_t>(crc32_z(0, reinterpret_cast<const Bytef*>(records_.data()), used_)));
  p = put(p, static_cast<std::uint32_t>(compression_name_.size()));
  p = put_bytes(p, compression_name_.data(), compression_name_.size());
  p = put(p, static_cast<std::uint64_t>(compressed));
  const std::size_t chunk_length = head + compressed;

  // Its message indexes, one per channel with messages in it.
  const auto first_index = static_cast<std::uint32_t>(index_offsets_.size() / 2);
  try {  // the summary's lists: reserved at open for kReservedChunks chunks, amortised growth after
    grow(index_offsets_, 2 * chunk_channels_.size());
    grow(chunks_, 1);
  } catch (...) {
    note_error(ENOMEM);
    return;
  }
  p = out_.data() + chunk_length;
  for (const std::uint16_t ch : chunk_channels_) {
    const std::vector<std::uint64_t>& entries = channels_[ch].index;
    index_offsets_.push_back(ch);
    index_offsets_.push_back(offset_ + static_cast<std::uint64_t>(p - out_.data()));
    p = put(p, static_cast<std::uint8_t>(kMessageIndex));
    p = put(p, static_cast<std::uint64_t>(2 + 4 + 8 * entries.size()));
    p = put(p, ch);
    p = put(p, static_cast<std::uint32_t>(8 * entries.size()));
    for (const std::uint64_t v : entries) p = put(p, v);
  }
  const std::size_t total = static_cast<std::size_t>(p - out_.data());

  const std::uint64_t chunk_offset = offset_;
  write_out(out_.data(), total);  // the chunk and its indexes at once: a crash cuts at most this
  if (errno_ != 0) return;
  chunks_.push_back(ChunkInfo{chunk_start_ns_, chunk_end_ns_, chunk_offset, chunk_length,
                              total - chunk_length, compressed, used_, first_index,
                              static_cast<std::uint32_t>(chunk_channels_.size())});
  if (messages_on_disk_ == 0 || chunk_start_ns_ < start_ns_) start_ns_ = chunk_start_ns_;
  if (messages_on_disk_ == 0 || chunk_end_ns_ > end_ns_) end_ns_ = chunk_end_ns_;
  messages_on_disk_ += chunk_messages_;
  for (const std::uint16_t ch : chunk_channels_) channels_[ch].index.clear();
  chunk_channels_.clear();
  used_ = 0;
  chunk_messages_ = 0;
}

void McapWriter::close() {
  if (fd_ < 0) return;
  close_chunk();
  if (errno_ == 0) {
    std::vector<std::byte> tail;
    Builder b(tail);
    std::size_t at = b.begin(kDataEnd);
    b.num(data_crc_);  // every byte before the data end record
    b.end(at);
    const std::uint64_t summary_start = offset_ + tail.size();
    struct Group {
      Op op;
      std::uint64_t start, length;
    };
    std::vector<Group> groups;
    auto group = [&](Op op, std::size_t from) {
      if (tail.size() > from) groups.push_back({op, offset_ + from, tail.size() - from});
    };
    std::size_t from = tail.size();
    b.raw(schemas_.data(), schemas_.size());
    group(kSchema, from);
    from = tail.size();
    b.raw(channel_records_.data(), channel_records_.size());
    group(kChannel, from);

    from = tail.size();
    at = b.begin(kStatistics);
    b.num(messages_on_disk_);
    b.num(schema_count_);
    b.num(static_cast<std::uint32_t>(channels_.size()));
    b.num(std::uint32_t{0});  // attachments
    b.num(std::uint32_t{0});  // metadata records
    b.num(static_cast<std::uint32_t>(chunks_.size()));
    b.num(start_ns_);
    b.num(end_ns_);
    const std::size_t map_at = b.begin_field();
    for (std::size_t ch = 0; ch < channels_.size(); ++ch) {
      b.num(static_cast<std::uint16_t>(ch));
      b.num(channels_[ch].count);
    }
    b.end_field(map_at);
    b.end(at);
    group(kStatistics, from);

    from = tail.size();
    for (const ChunkInfo& c : chunks_) {
      at = b.begin(kChunkIndex);
      b.num(c.start_ns);
      b.num(c.end_ns);
      b.num(c.offset);
      b.num(c.length);
      const std::size_t offsets_at = b.begin_field();
      for (std::uint32_t i = 0; i < c.indexes; ++i) {
        b.num(static_cast<std::uint16_t>(index_offsets_[2 * (c.first_index + i)]));
        b.num(index_offsets_[2 * (c.first_index + i) + 1]);
      }
      b.end_field(offsets_at);
      b.num(c.index_length);
      b.str(compression_name_);
      b.num(c.compressed_size);
      b.num(c.uncompressed_size);
      b.end(at);
    }
    group(kChunkIndex, from);

    const std::uint64_t summary_offset_start = offset_ + tail.size();
    for (const Group& g : groups) {
      at = b.begin(kSummaryOffset);
      b.num(static_cast<std::uint8_t>(g.op));
      b.num(g.start);
      b.num(g.length);
      b.end(at);
    }
    const std::size_t summary_from = static_cast<std::size_t>(summary_start - offset_);
    b.num(static_cast<std::uint8_t>(kFooter));
    b.num(std::uint64_t{8 + 8 + 4});  // its length before the CRC that covers it
    b.num(summary_start);
    b.num(summary_offset_start);
    // From the summary's first byte through the footer's summary_offset_start field.
    b.num(static_cast<std::uint32_t>(
        crc32_z(0, reinterpret_cast<const Bytef*>(tail.data() + summary_from), tail.size() - summary_from)));
    b.raw(kMagic, sizeof kMagic);
    write_out(tail.data(), tail.size());
  }
  if (::close(fd_) != 0) note_error(errno);
  fd_ = -1;
  if (errno_ != 0) throw std::runtime_error(error());
  rename_part(path_, "recording");
}

bool McapWriter::is_open() const noexcept { return fd_ >= 0; }
const std::string& McapWriter::path() const noexcept { return path_; }
std::uint64_t McapWriter::messages() const noexcept { return messages_; }
std::uint64_t McapWriter::channel_messages(std::uint16_t channel) const noexcept {
  return channel < channels_.size() ? channels_[channel].count : 0;
}
std::uint64_t McapWriter::messages_on_disk() const noexcept { return messages_on_disk_; }
std::uint64_t McapWriter::chunks_on_disk() const noexcept { return chunks_.size(); }
bool McapWriter::failed() const noexcept { return errno_ != 0; }

std::string McapWriter::error() const {
  if (errno_ == 0) return {};
  return part_write_error(path_, std::strerror(errno_), "recording");
}

}  // namespace vmsim
