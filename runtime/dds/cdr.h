#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "runtime/dds/topics.h"

namespace vmsim::dds {

/// Serialises samples of the IDL types as vmsim's DDS writers send them: the 4-byte encapsulation
/// header of plain CDR (XCDR1) little endian, then the body from Cyclone DDS's own serialiser
/// (the type's marshalling ops), so that a recording carries exactly the bytes on the wire.
/// One per thread; its buffers are reused (they grow to the largest sample, then stay).
class CdrSerializer {
 public:
  CdrSerializer();
  ~CdrSerializer();
  CdrSerializer(const CdrSerializer&) = delete;
  CdrSerializer& operator=(const CdrSerializer&) = delete;

  /// The serialised sample (`sample` points to the C struct of `type`); valid until the next call.
  std::span<const std::byte> serialize(TopicType type, const void* sample) noexcept;

 private:
  struct Stream;
  Stream* stream_;
  std::vector<std::byte> out_;
};

/// Decodes a serialised sample of `type` (plain CDR, either byte order, with its encapsulation
/// header) into a new C struct, checked against the type first by Cyclone's normaliser: bytes that
/// do not decode as the type give nullptr and are never read into a struct. Free the sample with
/// dds_sample_free(sample, descriptor(type), DDS_FREE_ALL). `scratch` is reused between calls.
void* decode_sample(TopicType type, std::span<const std::byte> data, std::vector<char>& scratch);

}  // namespace vmsim::dds
