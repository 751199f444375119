#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace vmsim {

/// Reads an MCAP file (format version 0) front to back, as `vmsim play` needs it: schemas and
/// channels as they come, then every message of every chunk (zstd, lz4 or uncompressed, each
/// chunk's CRC-32 checked) and of the data section, in file order. A cut file (the `.part` of a
/// run that crashed) reads up to its last complete record; what stopped the reading is reported,
/// never thrown for a cut. Memory stays bounded by the file's size and 256 MiB per chunk
/// uncompressed, whatever the records claim. Not real-time.
class McapReader {
 public:
  struct Schema {
    std::uint16_t id = 0;
    std::string name, encoding;
    std::vector<std::byte> data;
  };
  struct Channel {
    std::uint16_t id = 0, schema_id = 0;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
  };
  struct Message {
    std::uint16_t channel_id = 0;
    std::uint32_t sequence = 0;
    std::uint64_t log_time_ns = 0, publish_time_ns = 0;
    std::span<const std::byte> data;  ///< valid during the callback
  };
  /// How a read ended.
  struct End {
    bool complete = false;  ///< the footer and closing magic were reached
    std::uint64_t messages = 0;
    std::uint64_t chunks = 0;
    std::string why;  ///< when not complete: where and why reading stopped
  };

  /// Opens the file and checks the magic and header. Throws std::runtime_error naming the file
  /// (missing, not MCAP, unsupported).
  explicit McapReader(const std::string& path);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::string& profile() const noexcept { return profile_; }
  const std::string& library() const noexcept { return library_; }

  /// Reads to the end, calling `on_message` for each message. Returning false from it stops the
  /// reading (End::why "stopped"). A malformed record (a CRC mismatch, a length beyond its record)
  /// ends the reading with End::why naming the byte offset; so does a cut.
  End read(const std::function<bool(const Message&)>& on_message);
  /// Back to the first record after the header (for --loop).
  void rewind();

  /// The schemas and channels met so far, by id.
  const std::map<std::uint16_t, Schema>& schemas() const noexcept { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const noexcept { return channels_; }

 private:
  bool records(std::span<const std::byte> bytes, std::uint64_t base, bool in_chunk,
               const std::function<bool(const Message&)>& on_message, End& end);

  std::string path_;
  std::FILE* f_ = nullptr;
  long first_record_ = 0;
  std::uint64_t file_bytes_ = 0;
  std::string profile_, library_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<std::byte> record_, chunk_;
};

}  // namespace vmsim
