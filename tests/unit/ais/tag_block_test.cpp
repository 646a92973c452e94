#include <catch2/catch.hpp>

#include "common/ais/checksum.hpp"
#include "common/ais/nmea_sentence.hpp"
#include "common/ais/tag_block.hpp"

using namespace vfleet::ais;

namespace {

std::string Tag(const std::string& body) { return body + "*" + FormatHexByte(NmeaChecksum(body)); }

}  // namespace

TEST_CASE("Tag block station, time, group and counts are parsed") {
  // A real ORBCOMM line from libais's test data: the checksum 55 is theirs.
  const auto t = ParseTagBlock("s:rORBCOMM104,q:u,c:1418172113,T:2014-12-10 00.41.53*55");
  REQUIRE(t);
  CHECK(t->source == std::optional<std::string>("rORBCOMM104"));
  CHECK(t->unix_time == std::optional<std::int64_t>(1418172113));
  CHECK_FALSE(t->group);

  const auto g = ParseTagBlock(Tag("g:1-2-1604,n:42,d:SHORE,r:17,t:hello"));
  REQUIRE(g);
  REQUIRE(g->group);
  CHECK(g->group->sentence == 1);
  CHECK(g->group->total == 2);
  CHECK(g->group->id == 1604);
  CHECK(g->line_count == std::optional<std::int64_t>(42));
  CHECK(g->destination == std::optional<std::string>("SHORE"));
  CHECK(g->relative_time == std::optional<std::int64_t>(17));
  CHECK(g->text == std::optional<std::string>("hello"));
}

TEST_CASE("Tag block errors: checksum, format, values") {
  const auto bad = ParseTagBlock("s:blah,c:1747818025*5A");  // pyais's deliberately wrong one
  REQUIRE_FALSE(bad);
  CHECK(bad.errors()[0].where == "tag block");
  CHECK(bad.errors()[0].message.find("mismatch") != std::string::npos);
  CHECK_FALSE(ParseTagBlock("g:1-2-73874*A"));  // one digit
  CHECK_FALSE(ParseTagBlock("s:station,c:1"));  // no checksum
  CHECK_FALSE(ParseTagBlock(Tag("")));
  CHECK_FALSE(ParseTagBlock(Tag("c:12x")));
  CHECK_FALSE(ParseTagBlock(Tag("c:")));
  CHECK_FALSE(ParseTagBlock(Tag("station")));
  CHECK_FALSE(ParseTagBlock(Tag("s:a,,c:1")));
  CHECK_FALSE(ParseTagBlock(Tag("g:2-1-5")));  // sentence 2 of 1
  CHECK_FALSE(ParseTagBlock(Tag("g:1-2")));
  CHECK_FALSE(ParseTagBlock(Tag("c:99999999999999999999999")));  // overflows int64
  CHECK(ParseTagBlock(Tag("x:vendor,c:5"))->unix_time == std::optional<std::int64_t>(5));
}

TEST_CASE("A sentence keeps its tag block: a bad tag block rejects the line") {
  const auto s = ParseSentence(
      "\\s:rORBCOMM104,q:u,c:1418172113,T:2014-12-10 00.41.53*55\\!AIVDM,1,1,,B,13F?Vv700<DJuLEtvep`iToV0<00,0*78");
  REQUIRE(s);
  REQUIRE(s->tag_block);
  CHECK(s->tag_block->source == std::optional<std::string>("rORBCOMM104"));
  CHECK(s->payload == "13F?Vv700<DJuLEtvep`iToV0<00");

  const auto unclosed = ParseSentence("\\s:x*00!AIVDM,1,1,,B,13F?Vv700<DJuLEtvep`iToV0<00,0*78");
  REQUIRE_FALSE(unclosed);
  CHECK(unclosed.errors()[0].where == "tag block");
  const auto bad = ParseSentence("\\g:1-2-73874*A\\!AIVDM,1,1,,A,15MrVH0000KH<:V:NtBLoqFP2H9:,0*2F");
  REQUIRE_FALSE(bad);
  CHECK(bad.errors()[0].where == "tag block");
}
