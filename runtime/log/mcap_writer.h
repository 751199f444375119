#pragma once
// MCAP recordings (docs/recording.md): the file format written from its specification, version 0.

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vmsim {

/// An MCAP file (format version 0) written by vmsim: magic, header, then schema and channel
/// records in the data section as they are added, messages gathered in chunks (zstd or lz4
/// compressed, each with its CRC-32 and followed by its message index records), and at close()
/// the data end, the summary section (schemas, channels, statistics, chunk indexes), the summary
/// offsets, the footer and the closing magic.
///
/// Written to `<path>.part` and renamed to `<path>` only by close(): a crash leaves a `.part`
/// file that a streaming reader reads up to its last complete chunk. A chunk is written out whole
/// (one write) when it reaches `chunk_bytes` or when close_chunk() is called (the recorder calls it
/// at least every 0.5 s of wall time). A message that would take the open chunk past `chunk_bytes`
/// goes into the next chunk; a single message bigger than that makes a chunk of its own.
///
/// Not real-time: called from the log writer's thread. write() reuses its buffers (no allocation
/// once the chunk buffer has grown to its size). The first I/O error is kept like CsvLog's:
/// failed() turns true, further writes are dropped, error() names the file, folder and cause.
class McapWriter {
 public:
  enum class Compression { kNone, kZstd, kLz4 };
  struct Options {
    Compression compression = Compression::kZstd;
    std::size_t chunk_bytes = 1u << 20;  ///< [B] uncompressed chunk size that closes a chunk
    std::string profile = "ros2";        ///< the header's profile
    std::string library = "vmsim";       ///< the header's library (vmsim adds its version)
    int zstd_level = 1;                  ///< zstd's compression level (1: fastest)
  };
  using Metadata = std::map<std::string, std::string>;

  McapWriter() = default;
  ~McapWriter();  ///< Without close(): writes the open chunk, leaves `.part` (incomplete by its name).
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Creates `<path>.part`, writes the magic and the header. Throws std::runtime_error naming the path.
  void open(const std::string& path, Options options);
  /// A schema (e.g. name "sensor_msgs/msg/JointState", encoding "ros2msg", data its definition
  /// text); returns its id (1, 2, ...). Written to the data section at once.
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  /// A channel (e.g. topic "/joint_states", message_encoding "cdr"); returns its id (0, 1, ...).
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic,
                            std::string_view message_encoding, const Metadata& metadata = {});
  /// One message into the open chunk; sequence numbers count per channel from 0.
  /// Times in ns (vmsim: log time = publish time = simulated time). An unknown channel id, or a
  /// call before open() or after close() or a failure, writes nothing.
  void write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::span<const std::byte> data) noexcept;
  /// Writes the open chunk (if it holds any message) with its message indexes. For the recorder's
  /// time-based closing of chunks.
  void close_chunk() noexcept;
  /// Writes the last chunk and the summary, renames to the final path. Throws std::runtime_error
  /// on an I/O error, naming the file, its folder and the cause.
  void close();

  bool is_open() const noexcept;
  const std::string& path() const noexcept;
  /// Messages handed to write(), and those in chunks already in the file.
  std::uint64_t messages() const noexcept;
  /// Messages handed to write() on one channel (0 for an unknown id).
  std::uint64_t channel_messages(std::uint16_t channel) const noexcept;
  std::uint64_t messages_on_disk() const noexcept;
  std::uint64_t chunks_on_disk() const noexcept;
  bool failed() const noexcept;
  /// "write error on FILE.part (folder DIR): CAUSE", or empty. Non-RT (allocates).
  std::string error() const;

 private:
  struct Channel {
    std::uint16_t schema_id = 0;
    std::uint32_t sequence = 0;        // the next message's
    std::uint64_t count = 0;           // messages handed to write()
    std::vector<std::uint64_t> index;  // (log_time_ns, offset in the chunk's records) of the open chunk
  };
  struct ChunkInfo {  // one chunk index of the summary
    std::uint64_t start_ns, end_ns, offset, length, index_length, compressed_size, uncompressed_size;
    std::uint32_t first_index, indexes;  // its message index offsets in index_offsets_
  };

  void note_error(int err) noexcept;
  void write_out(const std::byte* data, std::size_t n) noexcept;  // at the end of the file
  void write_record_now(const std::vector<std::byte>& record) noexcept;

  int fd_ = -1;
  std::string path_;
  Options options_;
  std::string compression_name_;
  std::vector<std::byte> schemas_;          // the schema records, again for the summary
  std::vector<std::byte> channel_records_;  // the channel records, again for the summary
  std::uint16_t schema_count_ = 0;
  std::vector<Channel> channels_;
  std::vector<std::uint16_t> chunk_channels_;  // channels with messages in the open chunk, in order
  std::vector<std::byte> records_;             // the open chunk's records, uncompressed
  std::size_t used_ = 0;                       // bytes of records_ in use
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0, chunk_messages_ = 0;
  std::vector<std::byte> out_;             // a chunk record and its message indexes, as written
  std::vector<std::byte> zstd_workspace_;  // a static zstd context (no allocation while compressing)
  void* zstd_ = nullptr;                   // ZSTD_CCtx in zstd_workspace_
  void* lz4_ = nullptr;                    // LZ4F_cctx
  std::vector<ChunkInfo> chunks_;
  std::vector<std::uint64_t> index_offsets_;  // (channel id, file offset) pairs of every chunk's indexes
  std::uint64_t offset_ = 0;                  // bytes in the file
  std::uint32_t data_crc_ = 0;                // CRC-32 of those bytes
  std::uint64_t messages_ = 0, messages_on_disk_ = 0;
  std::uint64_t start_ns_ = 0, end_ns_ = 0;  // of the messages on disk
  int errno_ = 0;                            // the first I/O error's errno, 0 while none
};

}  // namespace vmsim
