// libFuzzer target: an arbitrary file through the MCAP reader (common/record/mcap_reader.hpp),
// which vfleet-record info and export, vfleet-replay, vfleet-view and vfleet-boat --replay all
// read recordings with. A recording is untrusted input: besides the sanitizers' checks, this
// traps if the report contradicts what the visitor saw (counts, a message on an unknown channel).
//
// Seeds: with VFLEET_FUZZ_WRITE_SEEDS=DIR set, the target writes small recordings of vfleet's own
// writer into DIR (zstd and uncompressed chunks, one cut short) and exits (deploy/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "common/record/mcap_reader.hpp"
#include "common/record/mcap_writer.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

using namespace vfleet;
using namespace vfleet::record;

using fuzz::Require;

class CountingVisitor final : public McapVisitor {
 public:
  void OnChannel(const McapChannel& c) override { channels.insert(c.id); }
  void OnMessage(const McapMessage& m) override {
    Require(channels.count(m.channel_id) == 1);
    ++messages;
  }
  std::set<std::uint16_t> channels;
  std::uint64_t messages = 0;
};

void WriteSeed(const std::string& path, Compression compression, int messages) {
  McapWriterOptions options;
  options.compression = compression;
  options.chunk_bytes = 256;  // several chunks in a small file
  auto writer = McapWriter::Open(path, options);
  if (!writer) std::exit(1);
  const auto schema = (*writer)->AddSchema("vfleet::wire::SimClock", "omgidl", "struct SimClock { uint64 t; };");
  const auto clock = (*writer)->AddChannel(schema, "vf_sim_clock", "cdr", {{"partition", "the sample's source"}});
  const auto other = (*writer)->AddChannel(schema, "vf_run_state", "cdr");
  for (int i = 0; i < messages; ++i) {
    std::vector<std::uint8_t> cdr{0, 1, 0, 0, static_cast<std::uint8_t>(i), 0, 0, 0, 0, 0, 0, 0};
    if (!(*writer)->Write(i % 3 ? clock : other, 1000u * static_cast<std::uint64_t>(i), 0, cdr.data(), cdr.size())) std::exit(1);
  }
  if (!(*writer)->Close()) std::exit(1);
}

// The first `keep` bytes of `from`: a recording whose writer was killed.
void WriteCut(const std::string& from, const std::string& to, long keep) {
  std::FILE* in = std::fopen(from.c_str(), "rb");
  std::FILE* out = std::fopen(to.c_str(), "wb");
  if (in == nullptr || out == nullptr) std::exit(1);
  for (int c; keep-- > 0 && (c = std::fgetc(in)) != EOF;) std::fputc(c, out);
  std::fclose(in);
  if (std::fclose(out) != 0) std::exit(1);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("VFLEET_FUZZ_WRITE_SEEDS")) {
    const std::string d(dir);
    WriteSeed(d + "/zstd.mcap", Compression::kZstd, 40);
    WriteSeed(d + "/plain.mcap", Compression::kNone, 40);
    WriteSeed(d + "/one.mcap", Compression::kNone, 1);
    WriteCut(d + "/zstd.mcap", d + "/cut.mcap", 700);  // inside the data: no summary, no footer
    std::exit(0);
  }
  // The reader takes a path: each input is written to one scratch file of this process.
  fuzz::ScratchFile::Create("input.mcap");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  CountingVisitor visitor;
  auto report = ReadMcap(fuzz::ScratchFile::Write(data, size), visitor);
  if (report) {
    Require(report->messages == visitor.messages);
    Require(report->chunk_bytes <= size);
    Require(report->truncated.empty() || !report->complete);
  } else {
    Require(!report.errors().empty() && !report.errors().front().message.empty());
  }
  return 0;
}
