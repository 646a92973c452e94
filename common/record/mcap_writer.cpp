#include "common/record/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <zstd.h>

#include "common/record/mcap_bytes.hpp"

namespace vfleet::record {

const char* CompressionName(Compression c) { return c == Compression::kZstd ? "zstd" : ""; }

namespace {

void PutMap(ByteSink& out, const std::map<std::string, std::string>& map) {
  ByteSink entries;
  for (const auto& [k, v] : map) {
    entries.String(k);
    entries.String(v);
  }
  out.U32(static_cast<std::uint32_t>(entries.bytes().size()));
  out.Raw(entries.bytes().data(), entries.bytes().size());
}

void PutSchema(ByteSink& out, const McapSchema& s) {
  const auto at = out.Open(Op::kSchema);
  out.U16(s.id);
  out.String(s.name);
  out.String(s.encoding);
  out.U32(static_cast<std::uint32_t>(s.data.size()));
  out.Raw(s.data.data(), s.data.size());
  out.Close(at);
}

void PutChannel(ByteSink& out, const McapChannel& c) {
  const auto at = out.Open(Op::kChannel);
  out.U16(c.id);
  out.U16(c.schema_id);
  out.String(c.topic);
  out.String(c.message_encoding);
  PutMap(out, c.metadata);
  out.Close(at);
}

}  // namespace

Result<std::unique_ptr<McapWriter>> McapWriter::Open(const std::string& path, McapWriterOptions options) {
  std::unique_ptr<McapWriter> w(new McapWriter());
  w->file_ = std::fopen(path.c_str(), "wb");
  if (w->file_ == nullptr) return Error{path, std::string("cannot create: ") + std::strerror(errno)};
  w->path_ = path;
  w->options_ = std::move(options);
  ByteSink head;
  head.Raw(kMcapMagic, sizeof kMcapMagic);
  const auto at = head.Open(Op::kHeader);
  head.String(w->options_.profile);
  head.String(w->options_.library);
  head.Close(at);
  auto written = w->Emit(head.bytes());
  if (!written) return written.errors();
  return w;
}

McapWriter::~McapWriter() {
  if (file_ != nullptr) (void)Close();
}

std::uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding, const std::string& data) {
  schemas_.push_back({static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data});
  ByteSink out;
  PutSchema(out, schemas_.back());
  Place(out.bytes());
  return schemas_.back().id;
}

// Before any chunk is open, straight into the data section; else into the open chunk, before the
// messages that will use it. Either way a reader meets it before its first message.
void McapWriter::Place(const std::vector<std::uint8_t>& record) {
  if (chunk_.empty()) {
    (void)Emit(record);  // a failure is sticky: the next Write or Close reports it
  } else {
    chunk_.insert(chunk_.end(), record.begin(), record.end());
  }
}

std::uint16_t McapWriter::AddChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  if (schema_id == 0 || schema_id > schemas_.size()) throw std::invalid_argument("McapWriter: unknown schema id");
  channels_.push_back({static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, metadata});
  ByteSink out;
  PutChannel(out, channels_.back());
  Place(out.bytes());
  return channels_.back().id;
}

Result<bool> McapWriter::Write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                               const std::uint8_t* data, std::size_t size) {
  if (channel_id == 0 || channel_id > channels_.size()) throw std::invalid_argument("McapWriter: unknown channel id");
  if (file_ == nullptr) return Error{path_, "written after Close()"};
  if (!chunk_.empty() && (chunk_.size() >= options_.chunk_bytes ||
                          log_time_ns >= chunk_start_ns_ + options_.chunk_span_ns)) {
    auto flushed = FlushChunk();
    if (!flushed) return flushed;
  }
  if (failed_) return Error{path_, "an earlier write failed"};
  ByteSink out;
  out.bytes().swap(chunk_);
  if (chunk_index_.empty()) chunk_start_ns_ = chunk_end_ns_ = log_time_ns;
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  chunk_index_[channel_id].emplace_back(log_time_ns, out.bytes().size());
  const auto at = out.Open(Op::kMessage);
  out.U16(channel_id);
  out.U32(static_cast<std::uint32_t>(channel_counts_[channel_id]++));
  out.U64(log_time_ns);
  out.U64(publish_time_ns);
  out.Raw(data, size);
  out.Close(at);
  out.bytes().swap(chunk_);
  if (message_count_ == 0) first_ns_ = last_ns_ = log_time_ns;
  first_ns_ = std::min(first_ns_, log_time_ns);
  last_ns_ = std::max(last_ns_, log_time_ns);
  ++message_count_;
  return true;
}

Result<bool> McapWriter::FlushChunk() {
  if (chunk_.empty()) return true;
  if (chunk_index_.empty()) {  // schemas or channels only: no chunk needed
    auto written = Emit(chunk_);
    chunk_.clear();
    return written;
  }
  std::vector<std::uint8_t> packed;
  if (options_.compression == Compression::kZstd) {
    packed.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n = ZSTD_compress(packed.data(), packed.size(), chunk_.data(), chunk_.size(), 1);
    if (ZSTD_isError(n)) return Error{path_, std::string("zstd: ") + ZSTD_getErrorName(n)};
    packed.resize(n);
  } else {
    packed = chunk_;
  }
  ChunkIndex index{};
  index.start_ns = chunk_start_ns_;
  index.end_ns = chunk_end_ns_;
  index.offset = offset_;
  index.compressed = packed.size();
  index.uncompressed = chunk_.size();
  ByteSink out;
  const auto at = out.Open(Op::kChunk);
  out.U64(chunk_start_ns_);
  out.U64(chunk_end_ns_);
  out.U64(chunk_.size());
  out.U32(Crc32(0, chunk_.data(), chunk_.size()));
  out.String(CompressionName(options_.compression));
  out.U64(packed.size());
  out.Raw(packed.data(), packed.size());
  out.Close(at);
  index.length = out.bytes().size();
  for (const auto& [channel, entries] : chunk_index_) {
    index.index_offsets[channel] = offset_ + out.bytes().size();
    const auto mi = out.Open(Op::kMessageIndex);
    out.U16(channel);
    out.U32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, record_offset] : entries) {
      out.U64(t);
      out.U64(record_offset);
    }
    out.Close(mi);
  }
  index.index_length = out.bytes().size() - index.length;
  chunk_indexes_.push_back(std::move(index));
  chunk_.clear();
  chunk_index_.clear();
  auto written = Emit(out.bytes());
  if (!written) return written;
  if (std::fflush(file_) != 0) return Error{path_, std::string("cannot write: ") + std::strerror(errno)};
  return true;
}

Result<bool> McapWriter::Emit(const std::vector<std::uint8_t>& bytes) {
  if (failed_) return Error{path_, "an earlier write failed"};
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    failed_ = true;
    return Error{path_, std::string("cannot write: ") + std::strerror(errno)};
  }
  data_crc_ = Crc32(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
  return true;
}

Result<bool> McapWriter::Close() {
  if (file_ == nullptr) return true;
  Errors errors;
  if (auto flushed = FlushChunk(); !flushed) errors = flushed.errors();
  ByteSink end;
  const auto at = end.Open(Op::kDataEnd);
  end.U32(data_crc_);
  end.Close(at);
  if (auto written = Emit(end.bytes()); !written && errors.empty()) errors = written.errors();

  // The summary: one group per record kind, each located by a summary offset record.
  const std::uint64_t summary_start = offset_;
  ByteSink summary;
  struct Group {
    Op op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Op op, auto&& put) {
    const std::uint64_t start = summary.bytes().size();
    put();
    if (summary.bytes().size() > start) groups.push_back({op, summary_start + start, summary.bytes().size() - start});
  };
  group(Op::kSchema, [&] {
    for (const auto& s : schemas_) PutSchema(summary, s);
  });
  group(Op::kChannel, [&] {
    for (const auto& c : channels_) PutChannel(summary, c);
  });
  group(Op::kStatistics, [&] {
    const auto st = summary.Open(Op::kStatistics);
    summary.U64(message_count_);
    summary.U16(static_cast<std::uint16_t>(schemas_.size()));
    summary.U32(static_cast<std::uint32_t>(channels_.size()));
    summary.U32(0);  // attachments
    summary.U32(0);  // metadata
    summary.U32(static_cast<std::uint32_t>(chunk_indexes_.size()));
    summary.U64(first_ns_);
    summary.U64(last_ns_);
    summary.U32(static_cast<std::uint32_t>(channel_counts_.size() * 10));
    for (const auto& [channel, count] : channel_counts_) {
      summary.U16(channel);
      summary.U64(count);
    }
    summary.Close(st);
  });
  group(Op::kChunkIndex, [&] {
    for (const auto& c : chunk_indexes_) {
      const auto ci = summary.Open(Op::kChunkIndex);
      summary.U64(c.start_ns);
      summary.U64(c.end_ns);
      summary.U64(c.offset);
      summary.U64(c.length);
      summary.U32(static_cast<std::uint32_t>(c.index_offsets.size() * 10));
      for (const auto& [channel, off] : c.index_offsets) {
        summary.U16(channel);
        summary.U64(off);
      }
      summary.U64(c.index_length);
      summary.String(CompressionName(options_.compression));
      summary.U64(c.compressed);
      summary.U64(c.uncompressed);
      summary.Close(ci);
    }
  });
  const std::uint64_t summary_offset_start = summary_start + summary.bytes().size();
  for (const auto& g : groups) {
    const auto so = summary.Open(Op::kSummaryOffset);
    summary.U8(static_cast<std::uint8_t>(g.op));
    summary.U64(g.start);
    summary.U64(g.length);
    summary.Close(so);
  }
  // The footer; its CRC covers the summary up to and including summary_offset_start.
  summary.U8(static_cast<std::uint8_t>(Op::kFooter));
  summary.U64(20);
  summary.U64(summary_start);
  summary.U64(summary_offset_start);
  summary.U32(Crc32(0, summary.bytes().data(), summary.bytes().size()));
  summary.Raw(kMcapMagic, sizeof kMcapMagic);
  if (auto written = Emit(summary.bytes()); !written && errors.empty()) errors = written.errors();
  if (std::fclose(file_) != 0 && errors.empty()) errors.push_back({path_, std::string("cannot close: ") + std::strerror(errno)});
  file_ = nullptr;
  if (!errors.empty()) return errors;
  return true;
}

}  // namespace vfleet::record
