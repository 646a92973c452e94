#include "common/ais/nmea_sentence.hpp"

#include <charconv>
#include <vector>

#include "common/ais/checksum.hpp"
#include "common/ais/text_util.hpp"

namespace vfleet::ais {
namespace {

std::vector<std::string_view> SplitFields(std::string_view text) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(text.substr(start));
      return fields;
    }
    fields.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
}

bool IsUpper(char c) noexcept { return c >= 'A' && c <= 'Z'; }

std::optional<int> SingleDigit(std::string_view field, int lo, int hi) {
  if (field.size() != 1 || field[0] < '0' || field[0] > '9') return std::nullopt;
  const int value = field[0] - '0';
  if (value < lo || value > hi) return std::nullopt;
  return value;
}

ReceiverMetadata ParseMetadata(std::string_view text) {
  ReceiverMetadata meta;
  meta.text = std::string(text);
  const auto fields = SplitFields(text);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string_view f = fields[i];
    if (i + 1 == fields.size() && IsAllDigits(f) && f.size() <= 18) {
      std::int64_t t = 0;
      std::from_chars(f.data(), f.data() + f.size(), t);
      meta.unix_time = t;
    } else if (f.size() > 1 && (f[0] == 'r' || f[0] == 'b')) {
      meta.station = std::string(f.substr(1));
    }
  }
  return meta;
}

// The address field names the sentence: '!' + talker + formatter, e.g. "!AIVDM".
Result<std::pair<std::string, bool>> ParseAddress(std::string_view sentence) {
  const auto end = sentence.find_first_of(",*");
  const std::string_view address = sentence.substr(0, end);
  const bool looks_ais = address.size() == 6 && (address.substr(3) == "VDM" || address.substr(3) == "VDO");
  if (address.empty() || (address[0] != '!' && address[0] != '$')) {
    return Error{"sentence", "not an NMEA sentence (no '!' or '$' at the start): '" +
                                 Excerpt(sentence, 24) + "'"};
  }
  if (!looks_ais) {
    return Error{"sentence", "not an AIS VDM/VDO sentence: '" + Excerpt(address, 12) + "'"};
  }
  if (address[0] != '!') {
    return Error{"sentence", "AIS sentences are encapsulated and start with '!', not '$'"};
  }
  if (!IsUpper(address[1]) || !IsUpper(address[2])) {
    return Error{"sentence", "talker id '" + Excerpt(address.substr(1, 2)) +
                                 "' is not two upper-case letters"};
  }
  return std::make_pair(std::string(address.substr(1, 2)), address.substr(3) == "VDO");
}

}  // namespace

bool IsArmourCharacter(char c) noexcept { return (c >= '0' && c <= 'W') || (c >= '`' && c <= 'w'); }

Result<Sentence> ParseSentence(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' ' ||
                           line.back() == '\t')) {
    line.remove_suffix(1);
  }
  if (line.size() > kMaxLineLength) {
    return Error{"line", "longer than " + std::to_string(kMaxLineLength) + " characters"};
  }
  // NMEA 0183 is printable ASCII; anything else is line noise, and must not reach the outputs
  // (JSON needs valid UTF-8, a terminal needs no control characters).
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto byte = static_cast<unsigned char>(line[i]);
    if (byte < 0x20 || byte > 0x7E) {
      return Error{"line", "byte 0x" + FormatHexByte(byte) + " at column " + std::to_string(i + 1) +
                               " is not printable ASCII"};
    }
  }

  Sentence out;
  std::string_view rest = line;
  if (!rest.empty() && rest[0] == '\\') {
    const auto close = rest.find('\\', 1);
    if (close == std::string_view::npos) return Error{"tag block", "no closing '\\'"};
    auto tag = ParseTagBlock(rest.substr(1, close - 1));
    if (!tag) return tag.errors();
    out.tag_block = std::move(tag).value();
    rest = rest.substr(close + 1);
  }

  auto address = ParseAddress(rest);
  if (!address) return address.errors();
  out.talker = address->first;
  out.own_ship = address->second;

  const auto star = rest.find('*');
  if (star == std::string_view::npos) return Error{"checksum", "missing ('*hh' after the fill bits)"};
  const std::string_view body = rest.substr(1, star - 1);
  const std::string_view after = rest.substr(star + 1);
  const auto given = ParseHexByte(after.substr(0, 2));
  if (!given) {
    return Error{"checksum", "expected two hexadecimal digits after '*', got '" +
                                 Excerpt(after.substr(0, 2)) + "'"};
  }
  const std::string_view trailer = after.substr(2);
  if (!trailer.empty() && trailer[0] != ',') {
    // A third digit or stray text could as well be a damaged checksum: refuse rather than guess.
    return Error{"after checksum", "unexpected text '" + Excerpt(trailer) + "'"};
  }
  const std::uint8_t computed = NmeaChecksum(body);
  if (computed != *given) {
    return Error{"checksum", "mismatch: computed " + FormatHexByte(computed) + ", sentence says " +
                                 FormatHexByte(*given)};
  }
  if (!trailer.empty()) out.metadata = ParseMetadata(trailer.substr(1));

  const auto fields = SplitFields(body);
  if (fields.size() != 7) {
    return Error{"sentence", "expected 7 comma-separated fields, found " + std::to_string(fields.size())};
  }
  const auto count = SingleDigit(fields[1], 1, 9);
  if (!count) return Error{"fragment count", "expected a digit 1-9, got '" + Excerpt(fields[1]) + "'"};
  out.fragment_count = *count;
  const auto number = SingleDigit(fields[2], 1, *count);
  if (!number) {
    return Error{"fragment number", "expected a digit 1-" + std::to_string(*count) + ", got '" +
                                        Excerpt(fields[2]) + "'"};
  }
  out.fragment_number = *number;
  if (!fields[3].empty()) {
    const auto seq = SingleDigit(fields[3], 0, 9);
    if (!seq) return Error{"sequence id", "expected empty or a digit 0-9, got '" + Excerpt(fields[3]) + "'"};
    out.sequence_id = *seq;
  }
  const std::string_view channel = fields[4];
  if (channel.size() > 1 ||
      (channel.size() == 1 && channel[0] != 'A' && channel[0] != 'B' && channel[0] != '1' &&
       channel[0] != '2')) {
    return Error{"channel", "expected A, B, 1, 2 or empty, got '" + Excerpt(channel) + "'"};
  }
  out.channel = channel.empty() ? '\0' : channel[0];

  const std::string_view payload = fields[5];
  if (payload.empty()) return Error{"payload", "empty"};
  for (std::size_t i = 0; i < payload.size(); ++i) {
    if (!IsArmourCharacter(payload[i])) {
      return Error{"payload", "character '" + Excerpt(payload.substr(i, 1)) + "' at position " +
                                  std::to_string(i + 1) + " is not six-bit armour"};
    }
  }
  out.payload = std::string(payload);
  const auto fill = SingleDigit(fields[6], 0, 5);
  if (!fill) return Error{"fill bits", "expected a digit 0-5, got '" + Excerpt(fields[6]) + "'"};
  out.fill_bits = *fill;
  return out;
}

}  // namespace vfleet::ais
