#include "common/ais/decoder.hpp"

#include <cstdlib>
#include <utility>

namespace vfleet::ais {
namespace {

std::string LinesNote(const std::vector<std::size_t>& lines) {
  if (lines.size() < 2) return std::string();
  std::string note = " (message on lines ";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i != 0) note += ", ";
    note += std::to_string(lines[i]);
  }
  return note + ")";
}

Provenance ProvenanceOf(const AssembledPayload& a) {
  Provenance p;
  p.lines = a.lines;
  p.talker = a.origin.talker;
  p.own_ship = a.origin.own_ship;
  p.channel = a.origin.channel;
  p.received_ns = a.received_ns;
  if (a.origin.tag_block) {
    p.source = a.origin.tag_block->source;
    p.unix_time = a.origin.tag_block->unix_time;
  }
  if (a.origin.metadata) {
    if (!p.source) p.source = a.origin.metadata->station;
    if (!p.unix_time) p.unix_time = a.origin.metadata->unix_time;
  }
  return p;
}

}  // namespace

bool TypeLabelLess::operator()(const std::string& a, const std::string& b) const {
  const long na = std::strtol(a.c_str(), nullptr, 10);
  const long nb = std::strtol(b.c_str(), nullptr, 10);
  if (na != nb) return na < nb;
  return a < b;
}

Decoder::Decoder(ReassemblyLimits limits) : reassembler_(limits) {}

void Decoder::Record(FeedResult& result, Rejections rejections) {
  for (auto& r : rejections) {
    ++stats_.rejected_lines;
    ++stats_.rejected_by_cause[r.error.where];
    result.rejections.push_back(std::move(r));
  }
}

void Decoder::DecodeAssembled(AssembledPayload assembled, FeedResult& result) {
  const auto reject_all = [&](const Errors& errors) {
    Rejections out;
    for (std::size_t line : assembled.lines) {
      for (const auto& e : errors) out.push_back({line, Error{e.where, e.message + LinesNote(assembled.lines)}});
    }
    Record(result, std::move(out));
  };

  auto bits = Bits::FromArmoured(assembled.payload, assembled.fill_bits);
  if (!bits) return reject_all(bits.errors());
  auto message = DecodeMessage(*bits);
  if (!message) return reject_all(message.errors());

  if (!IsSupported(*message)) {
    const MessageHeader& header = HeaderOf(*message);
    ++stats_.skipped;
    ++stats_.skipped_by_type[header.type];
    result.skipped.push_back({header, assembled.lines});
    return;
  }
  ++stats_.messages;
  ++stats_.decoded_by_type[TypeLabel(*message)];
  result.messages.push_back({std::move(message).value(), ProvenanceOf(assembled)});
}

FeedResult Decoder::Feed(std::string_view line, std::size_t line_number, std::uint64_t received_ns) {
  FeedResult result;
  ++stats_.lines;

  std::size_t first = 0;
  while (first < line.size() && (line[first] == ' ' || line[first] == '\t')) ++first;
  const std::string_view text = line.substr(first);
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos || text[0] == '#') {
    ++stats_.ignored_lines;
    return result;
  }

  auto sentence = ParseSentence(text);
  if (!sentence) {
    Rejections out;
    for (const auto& e : sentence.errors()) out.push_back({line_number, e});
    Record(result, std::move(out));
    return result;
  }
  ++stats_.sentences;

  auto step = reassembler_.Add(*sentence, line_number, received_ns);
  Record(result, std::move(step.rejections));
  if (step.message) DecodeAssembled(std::move(*step.message), result);
  return result;
}

FeedResult Decoder::Finish() {
  FeedResult result;
  Record(result, reassembler_.Flush());
  return result;
}

}  // namespace vfleet::ais
