#pragma once
// The MCAP container as the published specification (mcap.dev/spec, version 0) defines it: what
// the writer and the reader of this folder share. Every integer is little-endian; a record is an
// opcode byte, a uint64 content length and the content.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vfleet::record {

inline constexpr std::uint8_t kMcapMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

struct McapSchema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;  // "omgidl" for vfleet's
  std::string data;
};

struct McapChannel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // "cdr" for vfleet's
  std::map<std::string, std::string> metadata;
};

struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;      // when the recorder received it (wall clock)
  std::uint64_t publish_time_ns = 0;  // the writer's source timestamp
  std::vector<std::uint8_t> data;
};

enum class Compression { kNone, kZstd };

// "zstd", "" (none), as chunk records name them.
const char* CompressionName(Compression c);

}  // namespace vfleet::record
