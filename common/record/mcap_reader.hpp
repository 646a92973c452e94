#pragma once
// Reads an MCAP file from its start, record by record: schemas, channels and messages (inside
// chunks or not) go to a visitor in file order, every chunk's CRC and the data and summary CRCs
// are checked. A file that simply ends early (a writer killed mid-run) is not an error: every
// complete record before the cut is delivered and the report says where it ends. Anything else
// wrong (bad magic, a malformed record, a CRC mismatch) is an error naming the byte offset.

#include <cstdint>
#include <string>

#include "common/core/result.hpp"
#include "common/record/mcap_format.hpp"

namespace vfleet::record {

class McapVisitor {
 public:
  virtual ~McapVisitor() = default;
  virtual void OnSchema(const McapSchema&) {}
  virtual void OnChannel(const McapChannel&) {}
  virtual void OnMessage(const McapMessage&) {}
};

struct McapReadReport {
  std::string profile, library;
  std::uint64_t chunks = 0;
  std::uint64_t messages = 0;
  std::uint64_t chunk_bytes = 0;        // as stored (compressed)
  std::uint64_t chunk_bytes_plain = 0;  // uncompressed
  std::string compression;              // of the chunks ("" none; "zstd"; "mixed")
  bool summary = false;   // a summary section with a valid CRC was read
  bool complete = false;  // the footer and the closing magic are there
  std::string truncated;  // how the file ends early ("" when it does not)
};

Result<McapReadReport> ReadMcap(const std::string& path, McapVisitor& visitor);

}  // namespace vfleet::record
