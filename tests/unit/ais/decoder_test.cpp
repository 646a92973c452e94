#include <catch2/catch.hpp>

#include <map>

#include "ais_test_support.hpp"
#include "common/ais/decoder.hpp"

using namespace vfleet::ais;

namespace {

// Feeds lines numbered from 1 and collects everything, then finishes.
struct Run {
  std::vector<DecodedMessage> messages;
  std::vector<SkippedMessage> skipped;
  Rejections rejections;
  DecoderStatistics stats;
};

Run Feed(const std::vector<std::string>& lines, ReassemblyLimits limits = {}) {
  Decoder decoder(limits);
  Run run;
  const auto take = [&](FeedResult r) {
    for (auto& m : r.messages) run.messages.push_back(std::move(m));
    for (auto& s : r.skipped) run.skipped.push_back(std::move(s));
    for (auto& x : r.rejections) run.rejections.push_back(std::move(x));
  };
  for (std::size_t i = 0; i < lines.size(); ++i) take(decoder.Feed(lines[i], i + 1, 1000 * (i + 1)));
  take(decoder.Finish());
  run.stats = decoder.statistics();
  return run;
}

}  // namespace

TEST_CASE("Decoder: a two-sentence type 5 and a position report") {
  const auto run = Feed({
      "!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C",
      "!AIVDM,2,2,1,A,88888888880,2*25",
      "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A",
  });
  REQUIRE(run.messages.size() == 2);
  CHECK(std::get<StaticVoyageData>(run.messages[0].message).name == "EVER DIADEM");
  CHECK(run.messages[0].provenance.lines == std::vector<std::size_t>{1, 2});
  CHECK(run.messages[0].provenance.received_ns == 2000);
  CHECK(run.messages[1].provenance.lines == std::vector<std::size_t>{3});
  CHECK(run.rejections.empty());
  CHECK(run.stats.lines == 3);
  CHECK(run.stats.sentences == 3);
  CHECK(run.stats.messages == 2);
  CHECK(run.stats.decoded_by_type.at("5") == 1);
  CHECK(run.stats.decoded_by_type.at("1") == 1);
}

TEST_CASE("Decoder: every line is accounted for exactly once") {
  const std::vector<std::string> lines = {
      "",                                                   // ignored
      "# a comment",                                        // ignored
      "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A",    // decoded
      "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4B",    // checksum
      "!AIVDM,2,2,4,A,000000000000000,2*20",                // orphan
      "!AIVDM,1,1,,A,402B4L1uubaN`1d:>REe@jA028Gh,0*6B",    // type 4: skipped
      "$GPGGA,184353.07,1929.045,S,02410.506,E,1,04,2.6,100.00,M,-33.9,M,,0000*6D",  // not AIS
      "!AIVDM,2,1,9,B,55R3Vn82=ILTQ3KKS>1<D60Dq@E918U<F222221J1`?164vc03S1CCAD,0*2A",  // never done
      "   ",                                                // ignored
      "!AIVDM,1,1,,B,,0*25",                                // empty payload
  };
  const auto run = Feed(lines);
  std::map<std::size_t, int> seen;
  for (const auto& m : run.messages) for (auto l : m.provenance.lines) ++seen[l];
  for (const auto& s : run.skipped) for (auto l : s.lines) ++seen[l];
  for (const auto& r : run.rejections) ++seen[r.line];
  CHECK(seen == std::map<std::size_t, int>{{3, 1}, {4, 1}, {5, 1}, {6, 1}, {7, 1}, {8, 1}, {10, 1}});
  CHECK(run.stats.ignored_lines == 3);
  CHECK(run.stats.rejected_lines == 5);
  CHECK(run.stats.skipped_by_type.at(4) == 1);
  CHECK(run.stats.rejected_by_cause.at("checksum") == 1);
  CHECK(run.stats.rejected_by_cause.at("fragment") == 2);
  CHECK(run.stats.rejected_by_cause.at("sentence") == 1);
  CHECK(run.stats.rejected_by_cause.at("payload") == 1);
  REQUIRE(run.skipped.size() == 1);
  CHECK(run.skipped[0].header.type == 4);
}

TEST_CASE("Decoder: message-level errors are reported on every line of the message") {
  // A type 5 cut to 402 bits, in two sentences.
  std::string bits = test::Type5Bits({});
  bits.resize(402);
  const auto lines = test::MultiSentence(bits, 3, "B", 40);
  REQUIRE(lines.size() == 2);
  const auto run = Feed(lines);
  REQUIRE(run.rejections.size() == 2);
  CHECK(run.rejections[0].line == 1);
  CHECK(run.rejections[1].line == 2);
  CHECK(run.rejections[0].error.where == "message type 5");
  CHECK(run.rejections[0].error.message.find("lines 1, 2") != std::string::npos);
}

TEST_CASE("Decoder: provenance from tag blocks, USCG metadata, VDO and channel") {
  const auto run = Feed({
      "\\s:rORBCOMM104,q:u,c:1418172113,T:2014-12-10 00.41.53*55\\!AIVDM,1,1,,B,13F?Vv700<DJuLEtvep`iToV0<00,0*78",
      "!AIVDM,1,1,,B,15MuTpPP00INJMh@vq`00?vJ00S0,0*12,b003669950,1380725114",
      "!AIVDO,1,1,,,B3aC3LP00063aj7RNpl03wSUwP06,0*43",
  });
  REQUIRE(run.messages.size() == 3);
  const auto& tag = run.messages[0].provenance;
  CHECK(tag.source == std::optional<std::string>("rORBCOMM104"));
  CHECK(tag.unix_time == std::optional<std::int64_t>(1418172113));
  CHECK(tag.channel == 'B');
  CHECK(tag.talker == "AI");
  const auto& uscg = run.messages[1].provenance;
  CHECK(uscg.source == std::optional<std::string>("003669950"));
  CHECK(uscg.unix_time == std::optional<std::int64_t>(1380725114));
  const auto& own = run.messages[2].provenance;
  CHECK(own.own_ship);
  CHECK(own.channel == '\0');
  CHECK_FALSE(own.source);
}

TEST_CASE("Decoder: reassembly limits are passed through") {
  ReassemblyLimits limits;
  limits.max_sentences_between = 0;
  const auto lines = test::MultiSentence(test::Type5Bits({}), 1, "A");
  REQUIRE(lines.size() == 2);
  // A sentence in between is one too many.
  const auto run = Feed({lines[0], "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A", lines[1]}, limits);
  CHECK(run.messages.size() == 1);
  CHECK(run.rejections.size() == 2);
  CHECK(Feed({lines[0], lines[1]}, limits).messages.size() == 1);
}

TEST_CASE("Type labels order numerically") {
  const TypeLabelLess less;
  CHECK(less("2", "18"));
  CHECK(less("5", "24A"));
  CHECK(less("24A", "24B"));
  CHECK_FALSE(less("24B", "24A"));
  CHECK(less("21", "24A"));
}
