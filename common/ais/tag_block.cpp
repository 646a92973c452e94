#include "common/ais/tag_block.hpp"

#include <charconv>

#include "common/ais/checksum.hpp"
#include "common/ais/text_util.hpp"

namespace vfleet::ais {
namespace {

constexpr const char* kWhere = "tag block";

std::optional<std::int64_t> ParseInt(std::string_view text) {
  if (!IsAllDigits(text) && !(text.size() > 1 && text[0] == '-' && IsAllDigits(text.substr(1)))) {
    return std::nullopt;
  }
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<TagBlock::Group> ParseGroup(std::string_view text) {
  const auto first = text.find('-');
  const auto second = first == std::string_view::npos ? first : text.find('-', first + 1);
  if (second == std::string_view::npos) return std::nullopt;
  const auto sentence = ParseInt(text.substr(0, first));
  const auto total = ParseInt(text.substr(first + 1, second - first - 1));
  const auto id = ParseInt(text.substr(second + 1));
  if (!sentence || !total || !id || *sentence < 1 || *total < *sentence || *total > 99) {
    return std::nullopt;
  }
  return TagBlock::Group{static_cast<int>(*sentence), static_cast<int>(*total), *id};
}

}  // namespace

Result<TagBlock> ParseTagBlock(std::string_view content) {
  const auto star = content.rfind('*');
  if (star == std::string_view::npos) {
    return Error{kWhere, "missing checksum ('*hh' before the closing '\\')"};
  }
  const std::string_view body = content.substr(0, star);
  const auto given = ParseHexByte(content.substr(star + 1));
  if (!given) {
    return Error{kWhere, "checksum must be two hexadecimal digits, got '" +
                             Excerpt(content.substr(star + 1)) + "'"};
  }
  const std::uint8_t computed = NmeaChecksum(body);
  if (computed != *given) {
    return Error{kWhere, "checksum mismatch: computed " + FormatHexByte(computed) +
                             ", tag block says " + FormatHexByte(*given)};
  }
  if (body.empty()) return Error{kWhere, "no parameters"};

  TagBlock tag;
  std::size_t start = 0;
  while (start <= body.size()) {
    const auto comma = body.find(',', start);
    const std::string_view field =
        body.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    start = comma == std::string_view::npos ? body.size() + 1 : comma + 1;

    if (field.size() < 2 || field[1] != ':') {
      return Error{kWhere, "parameter '" + Excerpt(field) + "' is not of the form code:value"};
    }
    const char code = field[0];
    const std::string_view value = field.substr(2);
    switch (code) {
      case 's': tag.source = std::string(value); break;
      case 'd': tag.destination = std::string(value); break;
      case 't': tag.text = std::string(value); break;
      case 'c':
      case 'n':
      case 'r': {
        const auto number = ParseInt(value);
        if (!number) {
          return Error{kWhere, std::string("parameter ") + code + ": expected an integer, got '" +
                                   Excerpt(value) + "'"};
        }
        (code == 'c' ? tag.unix_time : code == 'n' ? tag.line_count : tag.relative_time) = *number;
        break;
      }
      case 'g': {
        tag.group = ParseGroup(value);
        if (!tag.group) {
          return Error{kWhere, "parameter g: expected sentence-total-id, got '" + Excerpt(value) + "'"};
        }
        break;
      }
      default: break;  // vendor extensions
    }
  }
  return tag;
}

}  // namespace vfleet::ais
