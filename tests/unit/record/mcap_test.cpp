// The MCAP writer and reader of common/record/: what is written is read back, in order, with its
// channels and schemas; a file cut anywhere yields its complete chunks and says where it ends;
// a flipped byte is a CRC error, not silently different data. The independent reader (the
// TypeScript @mcap/core) checks the same files in tests/integration/mcap_check.mjs.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/record/mcap_reader.hpp"
#include "common/record/mcap_writer.hpp"

namespace vfleet::record {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("vfleet-mcap-" + std::to_string(getpid()) + "-" + name)).string();
}

struct Collect final : McapVisitor {
  std::vector<McapSchema> schemas;
  std::vector<McapChannel> channels;
  std::vector<McapMessage> messages;
  void OnSchema(const McapSchema& s) override { schemas.push_back(s); }
  void OnChannel(const McapChannel& c) override { channels.push_back(c); }
  void OnMessage(const McapMessage& m) override { messages.push_back(m); }
};

std::vector<std::uint8_t> Payload(int i) {
  std::vector<std::uint8_t> p(static_cast<std::size_t>(8 + i % 40));
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = static_cast<std::uint8_t>(i * 31 + k);
  return p;
}

// 300 messages on two channels, small chunks so that there are many.
void WriteSample(const std::string& path, Compression compression) {
  McapWriterOptions options;
  options.compression = compression;
  options.chunk_bytes = 2000;
  auto w = McapWriter::Open(path, options);
  REQUIRE(w.ok());
  const auto schema = (*w)->AddSchema("vfleet::wire::A", "omgidl", "module vfleet { struct A { long x; }; };");
  const auto a = (*w)->AddChannel(schema, "vf_a", "cdr", {{"partition", ""}});
  const auto b = (*w)->AddChannel(schema, "vf_b", "cdr");
  for (int i = 0; i < 300; ++i) {
    const auto p = Payload(i);
    REQUIRE((*w)->Write(i % 3 == 0 ? b : a, 1000u + 10u * i, 500u + i, p.data(), p.size()).ok());
  }
  REQUIRE((*w)->Close().ok());
}

std::vector<char> Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void Put(const std::string& path, const std::vector<char>& bytes, std::size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(n));
}

TEST_CASE("an MCAP file reads back as written, with both compressions", "[record]") {
  for (auto compression : {Compression::kZstd, Compression::kNone}) {
    const std::string path = TempPath("roundtrip.mcap");
    WriteSample(path, compression);
    Collect got;
    auto report = ReadMcap(path, got);
    REQUIRE(report.ok());
    CHECK(report->complete);
    CHECK(report->summary);
    CHECK(report->truncated.empty());
    CHECK(report->library == "vfleet");
    CHECK(report->chunks > 3);
    REQUIRE(got.schemas.size() == 1);
    CHECK(got.schemas[0].name == "vfleet::wire::A");
    CHECK(got.schemas[0].encoding == "omgidl");
    REQUIRE(got.channels.size() == 2);
    CHECK(got.channels[0].topic == "vf_a");
    CHECK(got.channels[0].id == 1);
    CHECK(got.channels[0].metadata.count("partition") == 1);
    CHECK(got.channels[1].topic == "vf_b");
    REQUIRE(got.messages.size() == 300);
    std::uint32_t a_seq = 0, b_seq = 0;
    for (int i = 0; i < 300; ++i) {
      const McapMessage& m = got.messages[static_cast<std::size_t>(i)];
      CHECK(m.channel_id == (i % 3 == 0 ? 2 : 1));
      CHECK(m.sequence == (i % 3 == 0 ? b_seq++ : a_seq++));
      CHECK(m.log_time_ns == 1000u + 10u * i);
      CHECK(m.publish_time_ns == 500u + i);
      CHECK(m.data == Payload(i));
    }
    std::remove(path.c_str());
  }
}

TEST_CASE("a file cut at any length yields its complete chunks and says where it ends", "[record]") {
  const std::string path = TempPath("whole.mcap");
  const std::string cut = TempPath("cut.mcap");
  WriteSample(path, Compression::kZstd);
  const std::vector<char> whole = Bytes(path);
  Collect all;
  REQUIRE(ReadMcap(path, all).ok());
  std::uint64_t previous_messages = 0;
  for (std::size_t n = 8; n < whole.size(); n += 7) {
    Put(cut, whole, n);
    Collect got;
    auto report = ReadMcap(cut, got);
    INFO("cut at " << n << " of " << whole.size());
    REQUIRE(report.ok());
    CHECK_FALSE(report->complete);
    CHECK(report->truncated.find("ends at byte " + std::to_string(n)) != std::string::npos);
    // What is delivered is a prefix of the whole, and grows with the cut.
    REQUIRE(got.messages.size() <= all.messages.size());
    for (std::size_t i = 0; i < got.messages.size(); ++i) CHECK(got.messages[i].data == all.messages[i].data);
    CHECK(got.messages.size() >= previous_messages);
    previous_messages = got.messages.size();
  }
  CHECK(previous_messages == all.messages.size());  // the last cuts fall in the summary
  std::remove(path.c_str());
  std::remove(cut.c_str());
}

TEST_CASE("a file cut between two records says it ends after its last complete record", "[record]") {
  const std::string path = TempPath("magic.mcap");
  const std::vector<char> magic(kMcapMagic, kMcapMagic + 8);
  Put(path, magic, magic.size());
  Collect got;
  auto report = ReadMcap(path, got);
  REQUIRE(report.ok());
  CHECK_FALSE(report->complete);
  CHECK(report->truncated ==
        "the file ends at byte 8, after its last complete record and before any footer (its writer was stopped "
        "before closing it?): the 0 complete chunks before it were read");
  std::remove(path.c_str());
}

// Little-endian record fields, for files made by hand.
void PutU16(std::vector<char>& out, std::uint16_t v) {
  for (int i = 0; i < 2; ++i) out.push_back(static_cast<char>(v >> (8 * i)));
}
void PutU32(std::vector<char>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(v >> (8 * i)));
}
void PutString(std::vector<char>& out, const std::string& text) {
  PutU32(out, static_cast<std::uint32_t>(text.size()));
  out.insert(out.end(), text.begin(), text.end());
}
void PutRecord(std::vector<char>& out, std::uint8_t op, const std::vector<char>& content) {
  out.push_back(static_cast<char>(op));
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>(static_cast<std::uint64_t>(content.size()) >> (8 * i)));
  out.insert(out.end(), content.begin(), content.end());
}

TEST_CASE("a record running past the end of a closed file is corruption, not a cut", "[record]") {
  const std::string path = TempPath("overlong.mcap");
  WriteSample(path, Compression::kZstd);
  std::vector<char> bytes = Bytes(path);
  // The first chunk record (opcode 0x06), found by walking the records after the magic.
  std::size_t at = 8;
  while (at + 9 <= bytes.size() && bytes[at] != 0x06) {
    std::uint64_t length = 0;
    for (int i = 0; i < 8; ++i) length |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(bytes[at + 1 + i])) << (8 * i);
    at += 9 + length;
  }
  REQUIRE(at + 9 <= bytes.size());
  for (int i = 1; i <= 8; ++i) bytes[at + i] = static_cast<char>(i == 8 ? 0x80 : 0);  // 2^63 bytes long
  Put(path, bytes, bytes.size());
  Collect got;
  auto report = ReadMcap(path, got);
  REQUIRE_FALSE(report.ok());
  CHECK_THAT(ToString(report.errors()), Catch::Contains("byte " + std::to_string(at)) &&
                                            Catch::Contains("runs past the end of the file") && Catch::Contains("corrupt"));
  std::remove(path.c_str());
}

TEST_CASE("a channel defined again as another topic is refused where it is", "[record]") {
  std::vector<char> bytes(kMcapMagic, kMcapMagic + 8);
  std::vector<char> header, schema, first, second;
  PutString(header, "");
  PutString(header, "by hand");
  PutU16(schema, 1);
  PutString(schema, "vfleet::wire::A");
  PutString(schema, "omgidl");
  PutString(schema, "module vfleet { struct A { long x; }; };");
  for (auto [record, topic] : {std::pair{&first, "vf_a"}, std::pair{&second, "vf_b"}}) {
    PutU16(*record, 1);
    PutU16(*record, 1);
    PutString(*record, topic);
    PutString(*record, "cdr");
    PutU32(*record, 0);
  }
  PutRecord(bytes, 0x01, header);
  PutRecord(bytes, 0x03, schema);
  PutRecord(bytes, 0x04, first);
  PutRecord(bytes, 0x04, first);  // the same again: as a summary repeats it
  const std::size_t redefined_at = bytes.size();
  PutRecord(bytes, 0x04, second);
  const std::string path = TempPath("redefined.mcap");
  Put(path, bytes, bytes.size());
  Collect got;
  auto report = ReadMcap(path, got);
  REQUIRE_FALSE(report.ok());
  CHECK_THAT(ToString(report.errors()), Catch::Contains("byte " + std::to_string(redefined_at)) &&
                                            Catch::Contains("channel 1 defined again as 'vf_b'") &&
                                            Catch::Contains("already 'vf_a'"));
  std::remove(path.c_str());
}

TEST_CASE("a flipped byte in a chunk is a CRC or decompression error naming its offset", "[record]") {
  const std::string path = TempPath("flip.mcap");
  WriteSample(path, Compression::kNone);
  std::vector<char> bytes = Bytes(path);
  bytes[bytes.size() / 3] = static_cast<char>(bytes[bytes.size() / 3] ^ 0x5a);
  Put(path, bytes, bytes.size());
  Collect got;
  auto report = ReadMcap(path, got);
  REQUIRE_FALSE(report.ok());
  CHECK(ToString(report.errors()).find("byte ") != std::string::npos);
  std::remove(path.c_str());
}

TEST_CASE("random corruption anywhere is read or refused, never a crash", "[record]") {
  const std::string path = TempPath("random.mcap");
  const std::string bad = TempPath("random-bad.mcap");
  WriteSample(path, Compression::kZstd);
  const std::vector<char> whole = Bytes(path);
  std::uint32_t seed = 12345;
  auto next = [&] { return seed = seed * 1103515245u + 12345u; };
  int refused = 0;
  for (int round = 0; round < 400; ++round) {
    std::vector<char> bytes = whole;
    for (int k = 0; k < 1 + round % 4; ++k) bytes[next() % bytes.size()] = static_cast<char>(next() >> 16);
    Put(bad, bytes, bytes.size());
    Collect got;
    auto report = ReadMcap(bad, got);
    if (!report.ok()) {
      ++refused;
      CHECK_FALSE(ToString(report.errors()).empty());
    }
  }
  CHECK(refused > 0);
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

TEST_CASE("a file that is not MCAP is refused as such", "[record]") {
  const std::string path = TempPath("not.mcap");
  Put(path, std::vector<char>{'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'}, 11);
  Collect got;
  auto report = ReadMcap(path, got);
  REQUIRE_FALSE(report.ok());
  CHECK(ToString(report.errors()).find("not an MCAP file") != std::string::npos);
  std::remove(path.c_str());
  CHECK_FALSE(ReadMcap(TempPath("missing.mcap"), got).ok());
  auto folder = ReadMcap("/tmp", got);
  REQUIRE_FALSE(folder.ok());
  CHECK(ToString(folder.errors()) == "/tmp: is a folder, not a recording (a run folder holds its recording as run.mcap)");
}

}  // namespace
}  // namespace vfleet::record
