#include "runtime/dds/cdr.h"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <bit>
#include <cstring>
#include <limits>

#include "runtime/dds/topic_types.h"

namespace vmsim::dds {

namespace {
constexpr std::uint32_t kXcdr1 = 1;  // Cyclone's CDR_ENC_VERSION_1: plain CDR
// RTPS encapsulation identifier CDR_LE (0x0001, big endian on the wire), then the options, whose
// last two bits count the padding after the body (to a multiple of 4), as Cyclone writes them.
constexpr std::byte kHeader[4] = {std::byte{0x00}, std::byte{0x01}, std::byte{0x00}, std::byte{0x00}};
}  // namespace

struct CdrSerializer::Stream {
  dds_ostreamLE_t os{};
};

CdrSerializer::CdrSerializer() : stream_(new Stream) {
  dds_ostreamLE_init(&stream_->os, 4096, kXcdr1);
  out_.reserve(4096 + sizeof kHeader);
}

CdrSerializer::~CdrSerializer() {
  dds_ostreamLE_fini(&stream_->os);
  delete stream_;
}

std::span<const std::byte> CdrSerializer::serialize(TopicType type, const void* sample) noexcept {
  dds_ostreamLE_t& os = stream_->os;
  os.x.m_index = 0;  // the body's alignment counts from its first byte, as in Cyclone's serdata
  dds_stream_writeLE(&os, static_cast<const char*>(sample), descriptor(type)->m_ops);
  const std::size_t n = os.x.m_index, pad = (4 - n % 4) % 4;
  out_.resize(sizeof kHeader + n + pad);  // grows only for a larger sample than any before
  std::memcpy(out_.data(), kHeader, sizeof kHeader);
  out_[3] = static_cast<std::byte>(pad);
  std::memcpy(out_.data() + sizeof kHeader, os.x.m_buffer, n);
  std::memset(out_.data() + sizeof kHeader + n, 0, pad);
  return {out_.data(), out_.size()};
}

void* decode_sample(TopicType type, std::span<const std::byte> data, std::vector<char>& body) {
  if (data.size() < 4 || data.size() > std::numeric_limits<std::uint32_t>::max()) return nullptr;
  const auto b0 = std::to_integer<unsigned>(data[0]), b1 = std::to_integer<unsigned>(data[1]);
  if (b0 != 0 || b1 > 1) return nullptr;  // CDR_BE (00 00) or CDR_LE (00 01): plain CDR
  const bool little = b1 == 1;
  constexpr bool host_little = std::endian::native == std::endian::little;
  body.assign(reinterpret_cast<const char*>(data.data()) + 4,
              reinterpret_cast<const char*>(data.data()) + data.size());
  const dds_topic_descriptor_t* desc = descriptor(type);
  std::uint32_t off = 0;
  if (dds_stream_normalize_data(body.data(), &off, static_cast<std::uint32_t>(body.size()),
                                little != host_little, kXcdr1, desc->m_ops) == nullptr) {
    return nullptr;
  }
  void* sample = dds_alloc(desc->m_size);
  dds_istream_t is;
  dds_istream_init(&is, static_cast<std::uint32_t>(body.size()), body.data(), kXcdr1);
  dds_stream_read(&is, static_cast<char*>(sample), desc->m_ops);
  dds_istream_fini(&is);
  return sample;
}

}  // namespace vmsim::dds
