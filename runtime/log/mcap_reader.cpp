#include "runtime/log/mcap_reader.h"

#include "runtime/log/mcap_format.h"

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace vmsim {

namespace {

using namespace mcap;  // the format's opcodes and magic

constexpr std::uint64_t kMaxChunkBytes = 256ull << 20;  // uncompressed; vmsim writes 1 MiB chunks

/// Little-endian fields of one record; a read past its end sets `bad`.
struct Fields {
  std::span<const std::byte> b;
  std::size_t at = 0;
  bool bad = false;

  bool need(std::size_t n) {
    if (bad || b.size() - at < n) bad = true;
    return !bad;
  }
  template <typename T>
  T num() {
    if (!need(sizeof(T))) return 0;
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      v |= static_cast<T>(static_cast<T>(std::to_integer<unsigned>(b[at + i])) << (8 * i));
    at += sizeof(T);
    return v;
  }
  std::span<const std::byte> bytes(std::uint64_t n) {
    if (!need(static_cast<std::size_t>(n))) return {};
    auto s = b.subspan(at, static_cast<std::size_t>(n));
    at += static_cast<std::size_t>(n);
    return s;
  }
  std::string str() {
    const auto s = bytes(num<std::uint32_t>());
    return {reinterpret_cast<const char*>(s.data()), s.size()};
  }
  std::span<const std::byte> rest() { return bytes(b.size() - at); }
};

std::string hex_offset(std::uint64_t off) { return "byte " + std::to_string(off); }

}  // namespace

McapReader::McapReader(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "rb");
  if (f_ == nullptr) throw std::runtime_error(path + ": cannot open it: " + std::strerror(errno));
  unsigned char magic[8];
  if (std::fread(magic, 1, 8, f_) != 8 || std::memcmp(magic, kMagic, 8) != 0) {
    std::fclose(f_);
    f_ = nullptr;
    throw std::runtime_error(path + ": not an MCAP file (its first 8 bytes are not the MCAP magic)");
  }
  // the header record
  unsigned char head[9];
  if (std::fread(head, 1, 9, f_) != 9 || head[0] != kHeader) {
    std::fclose(f_);
    f_ = nullptr;
    throw std::runtime_error(path + ": an MCAP file without its header record");
  }
  std::uint64_t len = 0;
  for (int i = 0; i < 8; ++i) len |= static_cast<std::uint64_t>(head[1 + i]) << (8 * i);
  record_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(len, 1u << 20)));
  if (len > (1u << 20) || std::fread(record_.data(), 1, record_.size(), f_) != record_.size()) {
    std::fclose(f_);
    f_ = nullptr;
    throw std::runtime_error(path + ": its MCAP header record is cut or too long");
  }
  Fields h{record_};
  profile_ = h.str();
  library_ = h.str();
  first_record_ = std::ftell(f_);
  std::fseek(f_, 0, SEEK_END);
  file_bytes_ = static_cast<std::uint64_t>(std::ftell(f_));
  std::fseek(f_, first_record_, SEEK_SET);
}

McapReader::~McapReader() {
  if (f_ != nullptr) std::fclose(f_);
}

void McapReader::rewind() { std::fseek(f_, first_record_, SEEK_SET); }

bool McapReader::records(std::span<const std::byte> bytes, std::uint64_t base, bool in_chunk,
                         const std::function<bool(const Message&)>& on_message, End& end) {
  Fields r{bytes};
  while (r.at < bytes.size()) {
    const std::uint64_t at = base + r.at;
    const auto op = r.num<std::uint8_t>();
    const auto len = r.num<std::uint64_t>();
    const auto body = r.bytes(len);
    if (r.bad) {
      end.why = "a record cut at " + hex_offset(at) + (in_chunk ? " inside a chunk" : "");
      return false;
    }
    Fields c{body};
    if (op == kSchema) {
      Schema s;
      s.id = c.num<std::uint16_t>();
      s.name = c.str();
      s.encoding = c.str();
      const auto d = c.bytes(c.num<std::uint32_t>());
      s.data.assign(d.begin(), d.end());
      if (!c.bad) schemas_[s.id] = std::move(s);
    } else if (op == kChannel) {
      Channel ch;
      ch.id = c.num<std::uint16_t>();
      ch.schema_id = c.num<std::uint16_t>();
      ch.topic = c.str();
      ch.message_encoding = c.str();
      Fields m{c.bytes(c.num<std::uint32_t>())};
      while (!m.bad && m.at < m.b.size()) {
        std::string k = m.str();
        ch.metadata[k] = m.str();
      }
      if (!c.bad && !m.bad) channels_[ch.id] = std::move(ch);
    } else if (op == kMessage) {
      Message m;
      m.channel_id = c.num<std::uint16_t>();
      m.sequence = c.num<std::uint32_t>();
      m.log_time_ns = c.num<std::uint64_t>();
      m.publish_time_ns = c.num<std::uint64_t>();
      m.data = c.rest();
      if (c.bad) {
        end.why = "a message record too short at " + hex_offset(at);
        return false;
      }
      ++end.messages;
      if (!on_message(m)) {
        end.why = "stopped";
        return false;
      }
    } else if (op == kChunk && !in_chunk) {
      c.num<std::uint64_t>();  // message start time
      c.num<std::uint64_t>();  // message end time
      const auto size = c.num<std::uint64_t>();
      const auto crc = c.num<std::uint32_t>();
      const std::string compression = c.str();
      const auto packed = c.bytes(c.num<std::uint64_t>());
      if (c.bad) {
        end.why = "a malformed chunk at " + hex_offset(at);
        return false;
      }
      if (size > kMaxChunkBytes) {
        end.why = "a chunk at " + hex_offset(at) + " of " + std::to_string(size) +
                  " bytes uncompressed (this reader takes up to 256 MiB)";
        return false;
      }
      std::span<const std::byte> plain = packed;
      if (compression == "zstd" || compression == "lz4") {
        chunk_.resize(static_cast<std::size_t>(size));
        std::size_t got = 0;
        if (compression == "zstd") {
          got = ZSTD_decompress(chunk_.data(), chunk_.size(), packed.data(), packed.size());
          if (ZSTD_isError(got) != 0) got = ~std::size_t{0};
        } else {
          LZ4F_dctx* dctx = nullptr;
          if (LZ4F_isError(LZ4F_createDecompressionContext(&dctx, LZ4F_VERSION)) == 0) {
            std::size_t out = chunk_.size(), in = packed.size();
            const std::size_t rc = LZ4F_decompress(dctx, chunk_.data(), &out, packed.data(), &in, nullptr);
            got = LZ4F_isError(rc) != 0 ? ~std::size_t{0} : out;
            LZ4F_freeDecompressionContext(dctx);
          }
        }
        if (got != size) {
          end.why = "a chunk at " + hex_offset(at) + " does not decompress (" + compression + ")";
          return false;
        }
        plain = chunk_;
      } else if (!compression.empty()) {
        end.why = "a chunk at " + hex_offset(at) + " compressed with '" + compression +
                  "' (this reader knows zstd and lz4)";
        return false;
      } else if (plain.size() != size) {
        end.why = "an uncompressed chunk at " + hex_offset(at) + " of the wrong size";
        return false;
      }
      if (crc != 0 &&
          crc32(0L, reinterpret_cast<const Bytef*>(plain.data()), static_cast<uInt>(plain.size())) != crc) {
        end.why = "the CRC of the chunk at " + hex_offset(at) + " does not match its content";
        return false;
      }
      ++end.chunks;
      // chunk_ and record_ stay untouched inside: a chunk holds no chunk
      if (!records(plain, 0, true, on_message, end)) return false;
    } else if (op == kFooter && !in_chunk) {
      unsigned char magic[8];
      end.complete = std::fread(magic, 1, 8, f_) == 8 && std::memcmp(magic, kMagic, 8) == 0;
      if (!end.complete) end.why = "no closing magic after the footer";
      return false;
    }
    // other records (indexes, statistics, attachments, metadata, data end) carry no messages
  }
  return true;
}

McapReader::End McapReader::read(const std::function<bool(const Message&)>& on_message) {
  End end;
  while (true) {
    const long at = std::ftell(f_);
    unsigned char head[9];
    const std::size_t n = std::fread(head, 1, 9, f_);
    if (n == 0) {
      end.why = "the file ends after " + hex_offset(static_cast<std::uint64_t>(at)) + " without a footer";
      return end;
    }
    if (n < 9) {
      end.why = "a record cut at " + hex_offset(static_cast<std::uint64_t>(at));
      return end;
    }
    std::uint64_t len = 0;
    for (int i = 0; i < 8; ++i) len |= static_cast<std::uint64_t>(head[1 + i]) << (8 * i);
    if (len > file_bytes_ - static_cast<std::uint64_t>(at) - 9) {  // never allocate beyond the file
      end.why = "a record cut at " + hex_offset(static_cast<std::uint64_t>(at)) + " (it claims " +
                std::to_string(len) + " bytes)";
      return end;
    }
    record_.resize(9 + static_cast<std::size_t>(len));
    std::memcpy(record_.data(), head, 9);
    if (std::fread(record_.data() + 9, 1, static_cast<std::size_t>(len), f_) != len) {
      end.why = "a record cut at " + hex_offset(static_cast<std::uint64_t>(at));
      return end;
    }
    if (!records(record_, static_cast<std::uint64_t>(at), false, on_message, end)) return end;
  }
}

}  // namespace vmsim
