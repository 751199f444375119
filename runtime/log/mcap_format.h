#pragma once

#include <cstdint>

/// Facts of the MCAP format (version 0) that vmsim's writer and reader share.
namespace vmsim::mcap {

/// The record opcodes.
enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0b,
  kSummaryOffset = 0x0e,
  kDataEnd = 0x0f,
};
/// The magic at the start and the end of a file.
inline constexpr unsigned char kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
/// Every record's prefix: its opcode and its content's length.
inline constexpr unsigned kRecordPrefix = 1 + 8;

}  // namespace vmsim::mcap
