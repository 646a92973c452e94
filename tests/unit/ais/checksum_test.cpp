#include <catch2/catch.hpp>

#include "common/ais/checksum.hpp"

using namespace vfleet::ais;

TEST_CASE("NMEA checksum is the XOR of the characters between the delimiters") {
  // gpsd's AIVDM documentation example: "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A".
  CHECK(NmeaChecksum("AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0") == 0x4A);
  CHECK(NmeaChecksum("") == 0);
  CHECK(NmeaChecksum("A") == 'A');
  CHECK(NmeaChecksum("AA") == 0);
  CHECK(NmeaChecksum("AB") == ('A' ^ 'B'));
}

TEST_CASE("Checksum digits are exactly two hexadecimal digits of either case") {
  CHECK(ParseHexByte("4A") == std::optional<std::uint8_t>(0x4A));
  CHECK(ParseHexByte("4a") == std::optional<std::uint8_t>(0x4A));
  CHECK(ParseHexByte("00") == std::optional<std::uint8_t>(0));
  CHECK(ParseHexByte("ff") == std::optional<std::uint8_t>(255));
  CHECK_FALSE(ParseHexByte("4"));
  CHECK_FALSE(ParseHexByte("123"));
  CHECK_FALSE(ParseHexByte("G0"));
  CHECK_FALSE(ParseHexByte(""));
  CHECK_FALSE(ParseHexByte(" 4"));
  CHECK(FormatHexByte(0x0A) == "0A");
  CHECK(FormatHexByte(0xF3) == "F3");
}
