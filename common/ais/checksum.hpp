#pragma once
// NMEA 0183 checksums: the XOR of every character between the start delimiter ('!', '$' or the
// tag block's opening '\') and the '*', written as two hexadecimal digits.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vfleet::ais {

std::uint8_t NmeaChecksum(std::string_view body) noexcept;

// Exactly two hexadecimal digits, either case (some receivers write lower case).
std::optional<std::uint8_t> ParseHexByte(std::string_view text) noexcept;

// Upper case, two digits: what a well-behaved talker writes.
std::string FormatHexByte(std::uint8_t value);

}  // namespace vfleet::ais
