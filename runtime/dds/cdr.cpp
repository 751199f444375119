#include "runtime/dds/cdr.h"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <cstring>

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

}  // namespace vmsim::dds
