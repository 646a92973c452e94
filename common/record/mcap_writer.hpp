#pragma once
// Writes an MCAP file: messages in compressed chunks, each followed by its message indexes, then
// a summary (schemas, channels, statistics, chunk indexes, summary offsets) and the footer, so a
// reader can seek without reading the data. Chunks are closed by size and by age and flushed to
// the file at once: a writer killed mid-run leaves every closed chunk readable.

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/core/result.hpp"
#include "common/record/mcap_format.hpp"

namespace vfleet::record {

struct McapWriterOptions {
  Compression compression = Compression::kZstd;
  std::size_t chunk_bytes = 512 * 1024;        // uncompressed records per chunk, at most about
  std::uint64_t chunk_span_ns = 1000000000;    // log time a chunk may span (a killed writer loses less)
  std::string profile;                         // the header's profile ("" none: vfleet's is not ROS)
  std::string library = "vfleet";
};

class McapWriter {
 public:
  static Result<std::unique_ptr<McapWriter>> Open(const std::string& path, McapWriterOptions options = {});
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Ids from 1 (0 means "no schema" in MCAP). Their records are written at once (or into the open
  // chunk), and again in the summary.
  std::uint16_t AddSchema(const std::string& name, const std::string& encoding, const std::string& data);
  std::uint16_t AddChannel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  // The message's sequence is its channel's count so far.
  Result<bool> Write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                     const std::uint8_t* data, std::size_t size);
  // Closes the open chunk and writes the summary and footer; the file is complete after it.
  Result<bool> Close();

  std::uint64_t message_count() const { return message_count_; }
  std::uint64_t bytes_written() const { return offset_; }

 private:
  McapWriter() = default;
  Result<bool> FlushChunk();
  Result<bool> Emit(const std::vector<std::uint8_t>& bytes);
  void Place(const std::vector<std::uint8_t>& record);

  struct ChunkIndex {
    std::uint64_t start_ns, end_ns, offset, length, index_length, compressed, uncompressed;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };

  std::FILE* file_ = nullptr;
  std::string path_;
  McapWriterOptions options_;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  bool failed_ = false;
  std::vector<McapSchema> schemas_;
  std::vector<McapChannel> channels_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t message_count_ = 0;
  std::uint64_t first_ns_ = 0, last_ns_ = 0;
  // The open chunk: its records, their time span and each channel's (log time, offset) pairs.
  std::vector<std::uint8_t> chunk_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::vector<ChunkIndex> chunk_indexes_;
};

}  // namespace vfleet::record
