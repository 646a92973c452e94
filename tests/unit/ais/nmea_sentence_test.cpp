#include <catch2/catch.hpp>

#include "ais_test_support.hpp"
#include "common/ais/nmea_sentence.hpp"

using namespace vfleet::ais;

namespace {

std::string WhereOf(const std::string& line) {
  const auto s = ParseSentence(line);
  return s ? std::string("(accepted)") : s.errors()[0].where;
}

}  // namespace

TEST_CASE("A single-fragment sentence is split into its fields") {
  const auto s = ParseSentence("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A");
  REQUIRE(s);
  CHECK(s->talker == "AI");
  CHECK_FALSE(s->own_ship);
  CHECK(s->fragment_count == 1);
  CHECK(s->fragment_number == 1);
  CHECK_FALSE(s->sequence_id);
  CHECK(s->channel == 'A');
  CHECK(s->payload == "15RTgt0PAso;90TKcjM8h6g208CQ");
  CHECK(s->fill_bits == 0);
  CHECK_FALSE(s->tag_block);
  CHECK_FALSE(s->metadata);
}

TEST_CASE("Any talker, VDO, multi-fragment fields, CR LF and lower-case checksums") {
  const auto s = ParseSentence(test::WithChecksum("BSVDO,2,1,7,B,53aGulD0,0") + "\r\n");
  REQUIRE(s);
  CHECK(s->talker == "BS");
  CHECK(s->own_ship);
  CHECK(s->fragment_count == 2);
  CHECK(s->fragment_number == 1);
  CHECK(s->sequence_id == std::optional<int>(7));
  CHECK(s->channel == 'B');
  const std::string line = test::WithChecksum("ABVDM,1,1,,2,15RTgt0,4");
  std::string lower = line;
  lower[lower.size() - 1] = static_cast<char>(std::tolower(lower.back()));
  lower[lower.size() - 2] = static_cast<char>(std::tolower(lower[lower.size() - 2]));
  CHECK(ParseSentence(lower));
  CHECK(ParseSentence(test::WithChecksum("AIVDM,1,1,,,15RTgt0,0"))->channel == '\0');
  CHECK(ParseSentence(test::WithChecksum("AIVDM,1,1,,1,15RTgt0,0"))->channel == '1');
}

TEST_CASE("A wrong checksum is rejected and both values are named") {
  const auto s = ParseSentence("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4B");
  REQUIRE_FALSE(s);
  CHECK(s.errors()[0].where == "checksum");
  CHECK(s.errors()[0].message.find("4A") != std::string::npos);
  CHECK(s.errors()[0].message.find("4B") != std::string::npos);
}

TEST_CASE("Missing or malformed checksums are rejected") {
  CHECK(WhereOf("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0") == "checksum");
  CHECK(WhereOf("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4") == "checksum");
  CHECK(WhereOf("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4G") == "checksum");
  CHECK(WhereOf("!AIVDM") == "checksum");
  // A third digit could be a damaged checksum as well as noise.
  CHECK(WhereOf("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A3") == "after checksum");
  CHECK(WhereOf("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A\\x0d\\x0a") == "after checksum");
}

TEST_CASE("Receiver metadata after the checksum is kept, station and time parsed") {
  const auto s = ParseSentence(
      "!AIVDM,1,1,,B,15MuTpPP00INJMh@vq`00?vJ00S0,0*12,s123,d-045,T12.3,x1,r003669945,1234567890");
  REQUIRE(s);
  REQUIRE(s->metadata);
  CHECK(s->metadata->station == std::optional<std::string>("003669945"));
  CHECK(s->metadata->unix_time == std::optional<std::int64_t>(1234567890));
  CHECK(s->metadata->text == "s123,d-045,T12.3,x1,r003669945,1234567890");
  const auto b = ParseSentence("!AIVDM,1,1,,B,15MuTpPP00INJMh@vq`00?vJ00S0,0*12,b003669950,1380725114");
  REQUIRE(b);
  CHECK(b->metadata->station == std::optional<std::string>("003669950"));
}

TEST_CASE("Sentences that are not AIS are named as such") {
  CHECK(WhereOf("$GPGGA,184353.07,1929.045,S,02410.506,E,1,04,2.6,100.00,M,-33.9,M,,0000*6D") == "sentence");
  CHECK(WhereOf("foobar") == "sentence");
  CHECK(WhereOf("") == "sentence");
  CHECK(WhereOf("AIVDM,1,1,,B,15MuTpPP00INJMh@vq`00?vJ00S0,0*23") == "sentence");
  // Correct checksum, but AIS is an encapsulation sentence and must start with '!'.
  const std::string dollar = "$" + test::WithChecksum("AIVDM,1,1,,B,15MuTpPP00,0").substr(1);
  CHECK(WhereOf(dollar) == "sentence");
  CHECK(WhereOf(test::WithChecksum("AIVDX,1,1,,B,15MuTpPP00,0")) == "sentence");
  CHECK(WhereOf(test::WithChecksum("aiVDM,1,1,,B,15MuTpPP00,0")) == "sentence");
}

TEST_CASE("Each malformed field is blamed by name") {
  using test::WithChecksum;
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,B,15MuTpPP00,0,9")) == "sentence");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,B,15MuTpPP00")) == "sentence");
  CHECK(WhereOf(WithChecksum("AIVDM,,1,,B,15MuTpPP00,0")) == "fragment count");
  CHECK(WhereOf(WithChecksum("AIVDM,0,1,,B,15MuTpPP00,0")) == "fragment count");
  CHECK(WhereOf(WithChecksum("AIVDM,10,1,,B,15MuTpPP00,0")) == "fragment count");
  CHECK(WhereOf(WithChecksum("AIVDM,1,,,B,15MuTpPP00,0")) == "fragment number");
  CHECK(WhereOf(WithChecksum("AIVDM,1,2,,B,15MuTpPP00,0")) == "fragment number");
  CHECK(WhereOf(WithChecksum("AIVDM,2,0,1,B,15MuTpPP00,0")) == "fragment number");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,A,B,15MuTpPP00,0")) == "sequence id");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,12,B,15MuTpPP00,0")) == "sequence id");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,C,15MuTpPP00,0")) == "channel");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,AB,15MuTpPP00,0")) == "channel");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,a,15MuTpPP00,0")) == "channel");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,B,,0")) == "payload");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,B,15Mu TpP,0")) == "payload");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,B,15MuXpP,0")) == "payload");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,B,15MuTpPP00,")) == "fill bits");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,B,15MuTpPP00,6")) == "fill bits");
  CHECK(WhereOf(WithChecksum("AIVDM,1,1,,B,15MuTpPP00,x")) == "fill bits");
}

TEST_CASE("Bytes that are not printable ASCII are refused with their column") {
  const std::string good = test::WithChecksum("AIVDM,1,1,,B,15MuTpPP00,0") + ",b0036";
  for (const char bad : {'\xC9', '\x01', '\t', '\x7F'}) {
    std::string line = good;
    line.insert(line.size() - 2, 1, bad);
    const auto s = ParseSentence(line);
    REQUIRE_FALSE(s);
    CHECK(s.errors()[0].where == "line");
    CHECK(s.errors()[0].message.find("column " + std::to_string(good.size() - 1)) != std::string::npos);
  }
}

TEST_CASE("Overlong lines are refused before parsing") {
  const std::string good = test::WithChecksum("AIVDM,1,1,,B,15MuTpPP00,0");
  CHECK(ParseSentence(good + ",r" + std::string(kMaxLineLength - good.size() - 2, 'x')));
  CHECK(WhereOf(good + ",r" + std::string(kMaxLineLength, 'x')) == "line");
}
