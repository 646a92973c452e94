#include "common/record/mcap_reader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include <zlib.h>
#include <zstd.h>

#include "common/record/mcap_bytes.hpp"

namespace vfleet::record {

std::uint32_t Crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    const auto n = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = static_cast<std::uint32_t>(crc32(crc, data, n));
    data += n;
    size -= n;
  }
  return crc;
}

namespace {

// A chunk may not claim more than this uncompressed (vfleet writes 512 KiB; other writers a few
// MiB): a corrupt size must not allocate the machine.
constexpr std::uint64_t kMaxChunkBytes = 256ull << 20;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::string At(std::uint64_t offset) { return "byte " + std::to_string(offset); }

class Reader {
 public:
  Reader(const std::string& path, McapVisitor& visitor) : path_(path), visitor_(visitor) {}

  Result<McapReadReport> Run() {
    std::error_code ec;
    if (std::filesystem::is_directory(path_, ec)) {
      return Error{path_, "is a folder, not a recording (a run folder holds its recording as run.mcap)"};
    }
    // A recording is read with seeks, so only a regular file (a named pipe would hold open() for
    // ever, waiting for a writer).
    const auto type = std::filesystem::status(path_, ec).type();
    if (!ec && type != std::filesystem::file_type::regular) {
      return Error{path_, "is not a regular file: a recording is a file that can be read at any offset"};
    }
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path_.c_str(), "rb"));
    if (!file) return Error{path_, std::string("cannot open: ") + std::strerror(errno)};
    if (std::fseek(file.get(), 0, SEEK_END) != 0) return Error{path_, "cannot seek"};
    const long end = std::ftell(file.get());
    std::rewind(file.get());
    size_ = end < 0 ? 0 : static_cast<std::uint64_t>(end);
    std::uint8_t magic[8];
    if (size_ < 8 || std::fread(magic, 1, 8, file.get()) != 8 || std::memcmp(magic, kMcapMagic, 8) != 0) {
      return Error{path_, "not an MCAP file (no MCAP magic at byte 0)"};
    }
    // A file that ends in the magic was closed by its writer: a record running past its end is
    // corruption there, not a writer stopped mid-record.
    bool closed = false;
    if (size_ >= 16) {
      std::uint8_t tail[8];
      closed = std::fseek(file.get(), static_cast<long>(size_ - 8), SEEK_SET) == 0 &&
               std::fread(tail, 1, 8, file.get()) == 8 && std::memcmp(tail, kMcapMagic, 8) == 0;
      if (std::fseek(file.get(), 8, SEEK_SET) != 0) return Error{path_, "cannot seek"};
    }
    data_crc_ = Crc32(0, magic, 8);
    std::uint64_t offset = 8;
    std::vector<std::uint8_t> content;
    bool in_summary = false;
    std::uint32_t summary_crc = 0;
    while (offset < size_) {
      std::uint8_t head[9];
      if (size_ - offset < 9) return Truncated(offset, "a record header");
      if (std::fread(head, 1, 9, file.get()) != 9) return Error{path_ + " " + At(offset), "read failed"};
      const auto op = static_cast<Op>(head[0]);
      std::uint64_t length = 0;
      for (int i = 0; i < 8; ++i) length |= static_cast<std::uint64_t>(head[1 + i]) << (8 * i);
      if (length > size_ - offset - 9) {
        const std::string what = RecordName(op) + " record of " + std::to_string(length) + " bytes";
        if (closed) {
          return Error{path_ + " " + At(offset), "a " + what + " runs past the end of the file (" +
                                                     std::to_string(size_) +
                                                     " bytes), which its writer closed: the file is corrupt"};
        }
        return Truncated(offset, what);
      }
      content.resize(static_cast<std::size_t>(length));
      if (length > 0 && std::fread(content.data(), 1, content.size(), file.get()) != content.size()) {
        return Error{path_ + " " + At(offset), "read failed"};
      }
      const std::string where = path_ + " " + At(offset) + " (" + RecordName(op) + ")";
      if (op == Op::kFooter) {
        if (!in_summary) summary_start_ = offset;
        summary_crc = Crc32(summary_crc, head, 9);
        summary_crc = Crc32(summary_crc, content.data(), std::min<std::size_t>(16, content.size()));
        auto footer = Footer(content, summary_crc, where);
        if (!footer) return footer.errors();
        offset += 9 + length;
        std::uint8_t tail[8];
        if (size_ - offset < 8 || std::fread(tail, 1, 8, file.get()) != 8) return Truncated(offset, "the closing magic");
        if (std::memcmp(tail, kMcapMagic, 8) != 0) return Error{path_ + " " + At(offset), "no MCAP magic after the footer"};
        report_.complete = true;
        return report_;
      }
      if (op == Op::kDataEnd) {
        ByteSource in(content.data(), content.size());
        const std::uint32_t recorded = in.U32();
        if (!in.ok()) return Error{where, "too short"};
        if (recorded != 0 && recorded != data_crc_) return Error{where, "data section CRC mismatch: the file is corrupt"};
        in_summary = true;
        summary_start_ = offset + 9 + length;
        offset += 9 + length;
        continue;
      }
      if (in_summary) {
        summary_crc = Crc32(summary_crc, head, 9);
        summary_crc = Crc32(summary_crc, content.data(), content.size());
      } else {
        data_crc_ = Crc32(data_crc_, head, 9);
        data_crc_ = Crc32(data_crc_, content.data(), content.size());
        auto handled = Record(op, content.data(), content.size(), where, /*in_chunk=*/false);
        if (!handled) return handled.errors();
      }
      offset += 9 + length;
    }
    return Truncated(offset, "");  // the cut fell between two records: no footer came
  }

 private:
  static std::string RecordName(Op op) {
    switch (op) {
      case Op::kHeader: return "header";
      case Op::kFooter: return "footer";
      case Op::kSchema: return "schema";
      case Op::kChannel: return "channel";
      case Op::kMessage: return "message";
      case Op::kChunk: return "chunk";
      case Op::kMessageIndex: return "message index";
      case Op::kChunkIndex: return "chunk index";
      case Op::kStatistics: return "statistics";
      case Op::kSummaryOffset: return "summary offset";
      case Op::kDataEnd: return "data end";
      default: return "opcode " + std::to_string(static_cast<int>(op));
    }
  }

  // `what` is the record the file ends inside, or empty when it ends after a complete record.
  static bool SameChannel(const McapChannel& a, const McapChannel& b) {
    return a.schema_id == b.schema_id && a.topic == b.topic && a.message_encoding == b.message_encoding &&
           a.metadata == b.metadata;
  }

  McapReadReport Truncated(std::uint64_t offset, const std::string& what) {
    const std::string where = what.empty() ? ", after its last complete record and before any footer"
                                           : ", inside " + what + " that starts at byte " + std::to_string(offset);
    const std::string chunks = report_.chunks == 1
                                   ? "the 1 complete chunk before it was read"
                                   : "the " + std::to_string(report_.chunks) + " complete chunks before it were read";
    report_.truncated = "the file ends at byte " + std::to_string(size_) + where +
                        " (its writer was stopped before closing it?): " + chunks;
    return report_;
  }

  Result<bool> Footer(const std::vector<std::uint8_t>& content, std::uint32_t crc, const std::string& where) {
    ByteSource in(content.data(), content.size());
    const std::uint64_t summary_start = in.U64();
    in.U64();  // summary_offset_start
    const std::uint32_t recorded = in.U32();
    if (!in.ok()) return Error{where, "too short"};
    if (summary_start != 0) {
      if (summary_start != summary_start_) {
        return Error{where, "summary_start is " + std::to_string(summary_start) + ", the summary starts at " +
                                std::to_string(summary_start_)};
      }
      if (recorded != 0 && recorded != crc) return Error{where, "summary CRC mismatch: the file is corrupt"};
      report_.summary = true;
    }
    return true;
  }

  Result<bool> Record(Op op, const std::uint8_t* data, std::size_t size, const std::string& where, bool in_chunk) {
    ByteSource in(data, size);
    switch (op) {
      case Op::kHeader: {
        report_.profile = in.String();
        report_.library = in.String();
        break;
      }
      case Op::kSchema: {
        McapSchema s;
        s.id = in.U16();
        s.name = in.String();
        s.encoding = in.String();
        const std::uint32_t n = in.U32();
        const std::uint8_t* p = in.Take(n);
        if (!in.ok()) return Error{where, "malformed schema record"};
        s.data.assign(reinterpret_cast<const char*>(p), n);
        if (s.id == 0) return Error{where, "schema id 0 is reserved"};
        if (const auto known = schemas_.find(s.id);
            known != schemas_.end() &&
            (known->second.name != s.name || known->second.encoding != s.encoding || known->second.data != s.data)) {
          return Error{where, "schema " + std::to_string(s.id) + " defined again as '" + s.name + "', already '" +
                                  known->second.name + "' with other content"};
        }
        schemas_[s.id] = s;
        visitor_.OnSchema(s);
        break;
      }
      case Op::kChannel: {
        McapChannel c;
        c.id = in.U16();
        c.schema_id = in.U16();
        c.topic = in.String();
        c.message_encoding = in.String();
        const std::uint32_t map_bytes = in.U32();
        const std::uint8_t* p = in.Take(map_bytes);
        if (!in.ok()) return Error{where, "malformed channel record"};
        ByteSource map(p, map_bytes);
        while (map.ok() && map.remaining() > 0) {
          std::string k = map.String();
          std::string v = map.String();
          if (map.ok()) c.metadata[k] = v;
        }
        if (!map.ok()) return Error{where, "malformed metadata of channel " + std::to_string(c.id)};
        // A channel is written again in the summary, and may be in every chunk: the same each time.
        if (const auto known = channels_.find(c.id); known != channels_.end() && !SameChannel(known->second, c)) {
          return Error{where, "channel " + std::to_string(c.id) + " defined again as '" + c.topic + "' (schema " +
                                  std::to_string(c.schema_id) + "), already '" + known->second.topic + "' (schema " +
                                  std::to_string(known->second.schema_id) + ")"};
        }
        channels_[c.id] = c;
        visitor_.OnChannel(c);
        break;
      }
      case Op::kMessage: {
        McapMessage m;
        m.channel_id = in.U16();
        m.sequence = in.U32();
        m.log_time_ns = in.U64();
        m.publish_time_ns = in.U64();
        if (!in.ok()) return Error{where, "malformed message record"};
        if (channels_.count(m.channel_id) == 0) {
          return Error{where, "message on channel " + std::to_string(m.channel_id) + ", which no channel record defined before it"};
        }
        const std::size_t n = in.remaining();
        const std::uint8_t* p = in.Take(n);
        m.data.assign(p, p + n);
        ++report_.messages;
        visitor_.OnMessage(m);
        break;
      }
      case Op::kChunk: {
        if (in_chunk) return Error{where, "a chunk inside a chunk"};
        return Chunk(in, where);
      }
      default:
        break;  // indexes, attachments, metadata and unknown opcodes: nothing a sequential reader needs
    }
    if (!in.ok()) return Error{where, "malformed record"};
    return true;
  }

  Result<bool> Chunk(ByteSource& in, const std::string& where) {
    in.U64();  // message_start_time
    in.U64();  // message_end_time
    const std::uint64_t uncompressed_size = in.U64();
    const std::uint32_t uncompressed_crc = in.U32();
    const std::string compression = in.String();
    const std::uint64_t n = in.U64();
    const std::uint8_t* records = in.Take(n);
    if (!in.ok()) return Error{where, "malformed chunk record"};
    if (uncompressed_size > kMaxChunkBytes) return Error{where, "chunk claims " + std::to_string(uncompressed_size) + " bytes"};
    std::vector<std::uint8_t> plain;
    if (compression.empty()) {
      plain.assign(records, records + n);
    } else if (compression == "zstd") {
      // The frame says its size too: a record that disagrees is corrupt, before any allocation.
      const unsigned long long framed = ZSTD_getFrameContentSize(records, static_cast<std::size_t>(n));
      if (framed != ZSTD_CONTENTSIZE_UNKNOWN && framed != uncompressed_size) {
        return Error{where, "chunk says " + std::to_string(uncompressed_size) + " bytes uncompressed, its zstd frame " +
                                (framed == ZSTD_CONTENTSIZE_ERROR ? std::string("is not a zstd frame") : std::to_string(framed))};
      }
      plain.resize(static_cast<std::size_t>(uncompressed_size));
      const std::size_t got = ZSTD_decompress(plain.data(), plain.size(), records, static_cast<std::size_t>(n));
      if (ZSTD_isError(got)) return Error{where, std::string("zstd: ") + ZSTD_getErrorName(got)};
      plain.resize(got);
    } else {
      return Error{where, "chunk compression '" + compression + "' is not supported (this reader knows zstd and none)"};
    }
    if (plain.size() != uncompressed_size) {
      return Error{where, "chunk holds " + std::to_string(plain.size()) + " bytes, its record says " +
                              std::to_string(uncompressed_size)};
    }
    if (uncompressed_crc != 0 && Crc32(0, plain.data(), plain.size()) != uncompressed_crc) {
      return Error{where, "chunk CRC mismatch: the file is corrupt"};
    }
    ByteSource body(plain.data(), plain.size());
    while (body.remaining() > 0) {
      const std::size_t at = body.position();
      const auto op = static_cast<Op>(body.U8());
      const std::uint64_t length = body.U64();
      const std::uint8_t* p = body.Take(length);
      if (!body.ok()) return Error{where, "malformed record at offset " + std::to_string(at) + " of the chunk"};
      auto handled = Record(op, p, static_cast<std::size_t>(length),
                            where + ", " + RecordName(op) + " at offset " + std::to_string(at), /*in_chunk=*/true);
      if (!handled) return handled;
    }
    ++report_.chunks;
    report_.chunk_bytes += n;
    report_.chunk_bytes_plain += plain.size();
    if (report_.chunks == 1) report_.compression = compression;
    else if (report_.compression != compression) report_.compression = "mixed";
    return true;
  }

  std::string path_;
  McapVisitor& visitor_;
  McapReadReport report_;
  std::uint64_t size_ = 0;
  std::uint32_t data_crc_ = 0;
  std::uint64_t summary_start_ = 0;
  std::map<std::uint16_t, McapChannel> channels_;
  std::map<std::uint16_t, McapSchema> schemas_;
};

}  // namespace

Result<McapReadReport> ReadMcap(const std::string& path, McapVisitor& visitor) { return Reader(path, visitor).Run(); }

}  // namespace vfleet::record
