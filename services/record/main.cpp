// vfleet-record: records every sample of a fleet's DDS domain into an MCAP file (read-only: it
// publishes nothing), and reads recordings back: `info` (topics, counts, time span) and `export`
// (one topic as CSV).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "common/record/mcap_reader.hpp"
#include "common/record/mcap_writer.hpp"
#include "common/transport/raw_bus.hpp"
#include "services/common/service_support.hpp"
#include "services/record/mcap_recorder.hpp"
#include "services/record/wire_topics.hpp"
#include "services/common/command_line.hpp"

namespace {

using namespace vfleet;

constexpr int kRefusedInput = 2;

struct RecordOptions {
  service::DdsOptions dds;
  std::string out;
  std::vector<std::string> topics;
  std::string compression = "zstd";
  std::string ready_file;
  int ready_boats = 0;
  double duration_s = 0;
  double progress_every_s = 10;
};

bool Touch(const std::string& path) {
  std::ofstream f(path);
  return static_cast<bool>(f << "ready\n");
}

int Record(const RecordOptions& o) {
  const std::string who = "vfleet-record";
  service::DdsOptions dds = o.dds;
  if (dds.identity.empty()) dds.identity = "observer";  // a secure fleet's read-only role
  auto bus = service::MakeRawBus(dds, "record", who);
  if (!bus) return kRefusedInput;  // before the file: a refused start leaves none
  record::McapWriterOptions writer_options;
  writer_options.compression = o.compression == "none" ? record::Compression::kNone : record::Compression::kZstd;
  auto writer = record::McapWriter::Open(o.out, writer_options);
  if (!writer) {
    std::cerr << who << ": " << ToString(writer.errors()) << '\n';
    return kRefusedInput;
  }
  auto recorder = record::McapRecorder::Create(*bus, **writer, o.topics);
  if (!recorder) {
    std::cerr << who << ": " << ToString(recorder.errors()) << '\n';
    return kRefusedInput;
  }
  service::InstallStopHandlers();
  service::Log(who, "recording DDS domain " + std::to_string(o.dds.domain_id) + " (" + bus->transport_description() +
                        ") to " + o.out);
  const auto start = std::chrono::steady_clock::now();
  auto last_progress = start;
  bool ready = o.ready_file.empty();
  int status = 0;
  while (!service::StopRequested()) {
    // Batches, not a wake-up per sample: the readers buffer what arrives meanwhile (65536 each),
    // and a recorder that woke for every sample would take CPU the lock-step fleet needs.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    auto pumped = (*recorder)->Pump();
    if (!pumped) {
      std::cerr << who << ": " << ToString(pumped.errors()) << '\n';
      status = 1;
      break;
    }
    // Ready once every boat's commands and statuses are matched: the launcher starts physics then.
    if (!ready && (*recorder)->matched_writers("vf_actuator_command") >= o.ready_boats &&
        (*recorder)->matched_writers("vf_boat_status") >= o.ready_boats) {
      ready = Touch(o.ready_file);
    }
    const auto now = std::chrono::steady_clock::now();
    if (o.duration_s > 0 && now - start >= std::chrono::duration<double>(o.duration_s)) break;
    if (o.progress_every_s > 0 && now - last_progress >= std::chrono::duration<double>(o.progress_every_s)) {
      last_progress = now;
      service::Log(who, std::to_string((*writer)->message_count()) + " messages, " +
                            std::to_string((*writer)->bytes_written() / 1024) + " KiB written");
    }
  }
  // Stopping: what is still in flight is taken until the bus has been quiet for 200 ms (at most 2 s).
  const auto drain_until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (status == 0 && std::chrono::steady_clock::now() < drain_until) {
    const bool woke = bus->Wait(std::chrono::milliseconds(200));
    auto pumped = (*recorder)->Pump();
    if (!pumped) status = 1;
    if (!woke && pumped && *pumped == 0) break;
  }
  const auto dropped = (*recorder)->dropped();
  const std::string losses = (*recorder)->Losses();
  const auto messages = (*writer)->message_count();
  if (auto closed = (*writer)->Close(); !closed) {
    std::cerr << who << ": " << ToString(closed.errors()) << '\n';
    return 1;
  }
  service::Log(who, std::to_string(messages) + " messages recorded to " + o.out +
                        (dropped > 0 ? " (" + std::to_string(dropped) + " dropped: the recorder fell behind)" : ""));
  // A reader that fell behind a KEEP_LAST writer loses what the writer no longer holds: said, not hidden.
  if (!losses.empty()) service::Log(who, "samples lost (the writers' history moved on before they reached the recorder): " + losses);
  return status;
}

std::string Iso(std::uint64_t ns) {
  const std::time_t s = static_cast<std::time_t>(ns / 1000000000u);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03uZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<unsigned>(ns / 1000000u % 1000u));
  return buf;
}

struct Inventory final : record::McapVisitor {
  std::map<std::uint16_t, record::McapSchema> schemas;
  std::map<std::uint16_t, record::McapChannel> channels;
  std::map<std::uint16_t, std::uint64_t> counts;
  std::uint64_t first = 0, last = 0, messages = 0;
  void OnSchema(const record::McapSchema& s) override { schemas[s.id] = s; }
  void OnChannel(const record::McapChannel& c) override { channels[c.id] = c; }
  void OnMessage(const record::McapMessage& m) override {
    ++counts[m.channel_id];
    if (messages++ == 0) first = last = m.log_time_ns;
    first = std::min(first, m.log_time_ns);
    last = std::max(last, m.log_time_ns);
  }
};

int Info(const std::string& path) {
  Inventory inv;
  auto report = record::ReadMcap(path, inv);
  if (!report) {
    std::cerr << "vfleet-record: " << ToString(report.errors()) << '\n';
    return kRefusedInput;
  }
  std::printf("file:        %s\nlibrary:     %s\n", path.c_str(), report->library.c_str());
  std::printf("messages:    %llu\n", static_cast<unsigned long long>(inv.messages));
  if (inv.messages > 0) {
    std::printf("duration:    %.3f s\nstart:       %s\nend:         %s\n", static_cast<double>(inv.last - inv.first) * 1e-9,
                Iso(inv.first).c_str(), Iso(inv.last).c_str());
  }
  std::printf("chunks:      %llu, %s: %.1f KiB stored, %.1f KiB uncompressed\n",
              static_cast<unsigned long long>(report->chunks),
              report->compression.empty() ? "uncompressed" : report->compression.c_str(),
              static_cast<double>(report->chunk_bytes) / 1024, static_cast<double>(report->chunk_bytes_plain) / 1024);
  std::printf("channels:\n");
  for (const auto& [id, c] : inv.channels) {
    const auto s = inv.schemas.find(c.schema_id);
    std::printf("  (%u) %-22s %8llu msgs  : %s [%s/%s]\n", id, c.topic.c_str(),
                static_cast<unsigned long long>(inv.counts[id]), s == inv.schemas.end() ? "?" : s->second.name.c_str(),
                s == inv.schemas.end() ? "?" : s->second.encoding.c_str(), c.message_encoding.c_str());
  }
  if (!report->truncated.empty()) {
    std::printf("incomplete:  %s\n", report->truncated.c_str());
  } else {
    std::printf("summary:     %s\n", report->summary ? "present, CRCs valid" : "none");
  }
  return 0;
}

struct Exporter final : record::McapVisitor {
  const record::WireTopic* topic;
  std::ostream& out;
  std::uint16_t channel = 0;
  std::uint64_t rows = 0, bad = 0;
  std::string other_contract;
  Exporter(const record::WireTopic* t, std::ostream& o) : topic(t), out(o) {}
  void OnSchema(const record::McapSchema& s) override {
    if (other_contract.empty()) other_contract = transport::OtherWireContract(s.name, s.encoding, s.data);
  }
  void OnChannel(const record::McapChannel& c) override {
    if (c.topic == topic->name) channel = c.id;
  }
  void OnMessage(const record::McapMessage& m) override {
    if (m.channel_id != channel) return;
    auto ok = topic->csv_rows(m.data, out);
    if (ok) {
      ++rows;
    } else if (bad++ < 5) {
      std::cerr << "vfleet-record: " << topic->name << " message " << m.sequence << ": " << ToString(ok.errors()) << '\n';
    }
  }
};

int Export(const std::string& path, const std::string& topic_name, const std::string& out_path) {
  const record::WireTopic* topic = record::FindWireTopic(topic_name);
  if (topic == nullptr) {
    std::cerr << "vfleet-record: no topic '" << topic_name << "'; `vfleet-record info " << path << "` lists them\n";
    return kRefusedInput;
  }
  std::ofstream file;
  if (!out_path.empty()) {
    file.open(out_path);
    if (!file) {
      std::cerr << "vfleet-record: cannot write " << out_path << '\n';
      return kRefusedInput;
    }
  }
  std::ostream& out = out_path.empty() ? std::cout : file;
  out << topic->csv_header << '\n';
  Exporter exporter(topic, out);
  auto report = record::ReadMcap(path, exporter);
  if (!report) {
    std::cerr << "vfleet-record: " << ToString(report.errors()) << '\n';
    return kRefusedInput;
  }
  if (!report->truncated.empty()) std::cerr << "vfleet-record: " << path << ": " << report->truncated << '\n';
  if (exporter.bad > 0) {
    std::cerr << "vfleet-record: " << exporter.bad << " message(s) of " << topic->name << " did not decode"
              << (exporter.other_contract.empty() ? "" : ": " + exporter.other_contract) << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "vfleet-record: record a fleet's DDS traffic into an MCAP file, and read recordings.\n"
      "  vfleet-record --domain N -o run.mcap      record every topic until Ctrl-C (read-only participant)\n"
      "  vfleet-record info run.mcap               topics, message counts, time span, compression\n"
      "  vfleet-record export run.mcap --topic T   one topic's messages as CSV\n"
      "Messages are the CDR bytes as they came off the wire, schemas the project's IDL (omgidl):\n"
      "Foxglove and the MCAP tools open the files."};
  RecordOptions o;
  service::AddDdsOptions(app, o.dds);
  app.add_option("-o,--output", o.out, "The MCAP file to write (recording)");
  app.add_option("--topics", o.topics, "Record only these topics (default: all)")->delimiter(',');
  app.add_option("--compression", o.compression, "Chunk compression")->check(CLI::IsMember({"zstd", "none"}));
  app.add_option("--duration", o.duration_s, "Stop after this many wall seconds (default: at Ctrl-C or SIGTERM)")
      ->check(service::Positive());
  app.add_option("--progress-every", o.progress_every_s, "Wall seconds between progress lines (0: none)")
      ->check(service::NonNegative());
  app.add_option("--ready-file", o.ready_file,
                 "Create this file once --ready-boats boats' command and status writers are matched");
  app.add_option("--ready-boats", o.ready_boats, "See --ready-file");
  app.require_subcommand(0, 1);
  std::string file, topic, csv_out;
  auto* info = app.add_subcommand("info", "Summarise a recording: topics, counts, time span (like `mcap info`)");
  info->add_option("file", file, "An MCAP file")->required();
  auto* exp = app.add_subcommand("export", "Write one topic's messages as CSV (one row per state, contact, ...)");
  exp->add_option("file", file, "An MCAP file")->required();
  exp->add_option("--topic", topic, "The topic (vfleet-record info lists them)")->required();
  exp->add_flag("--csv", "CSV (the only format)");
  exp->add_option("-o,--output", csv_out, "Write to this file (default: stdout)");
  if (const auto exit_status = vfleet::service::ParseCommandLine(app, argc, argv)) return *exit_status;
  if (info->parsed()) return Info(file);
  if (exp->parsed()) return Export(file, topic, csv_out);
  if (o.out.empty()) {
    std::cerr << "vfleet-record: give -o FILE to record, or a subcommand (info, export); --help lists them\n";
    return kRefusedInput;
  }
  return Record(o);
}
