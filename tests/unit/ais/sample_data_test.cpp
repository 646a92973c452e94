// Tests on tests/data/ais/real-sample.nmea (see its SOURCES.md): real receiver output mixed
// with other projects' deliberately damaged lines.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>

#include "common/ais/contacts.hpp"
#include "common/ais/decoder.hpp"
#include "common/core/angles.hpp"

using namespace vfleet;
using namespace vfleet::ais;

namespace {

// The repository's sample (its folder is fixed at build time).
std::string SampleDir() { return VFLEET_AIS_SAMPLE_DIR; }

const std::string kSample = SampleDir() + "/real-sample.nmea";

std::vector<std::string> SampleLines() {
  std::ifstream in(kSample, std::ios::binary);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

struct Outcome {
  std::vector<DecodedMessage> messages;
  std::vector<SkippedMessage> skipped;
  Rejections rejections;
  DecoderStatistics stats;
  std::map<std::size_t, int> uses;  // line -> times it appears in any outcome
  std::map<std::size_t, std::vector<std::string>> causes;
};

Outcome DecodeAll(const std::vector<std::string>& lines) {
  Decoder decoder;
  Outcome o;
  const auto take = [&](FeedResult r) {
    for (auto& m : r.messages) {
      for (auto l : m.provenance.lines) ++o.uses[l];
      o.messages.push_back(std::move(m));
    }
    for (auto& s : r.skipped) {
      for (auto l : s.lines) ++o.uses[l];
      o.skipped.push_back(std::move(s));
    }
    for (auto& x : r.rejections) {
      ++o.uses[x.line];
      o.causes[x.line].push_back(x.error.where);
      o.rejections.push_back(std::move(x));
    }
  };
  for (std::size_t i = 0; i < lines.size(); ++i) take(decoder.Feed(lines[i], i + 1, i * 1'000'000ULL));
  take(decoder.Finish());
  o.stats = decoder.statistics();
  return o;
}

// The test's own reading of a line, independent of the decoder: the sentence after an optional
// tag block, its checksum digits, and whether they match.
struct Reading {
  bool encapsulated = false;  // starts with '!' (after the tag block)
  bool has_checksum = false;
  bool checksum_ok = false;
  bool clean_trailer = false;  // nothing after "*hh" except ",metadata"
  std::string sentence;
};

Reading Read(const std::string& line) {
  Reading r;
  std::string s = line;
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  if (!s.empty() && s[0] == '\\') {
    const auto close = s.find('\\', 1);
    if (close == std::string::npos) return r;
    s = s.substr(close + 1);
  }
  r.sentence = s;
  r.encapsulated = !s.empty() && s[0] == '!';
  const auto star = s.find('*');
  if (star == std::string::npos || star + 3 > s.size()) return r;
  const std::string digits = s.substr(star + 1, 2);
  if (!std::isxdigit(static_cast<unsigned char>(digits[0])) || !std::isxdigit(static_cast<unsigned char>(digits[1]))) {
    return r;
  }
  r.has_checksum = true;
  unsigned sum = 0;
  for (std::size_t i = 1; i < star; ++i) sum ^= static_cast<unsigned char>(s[i]);
  r.checksum_ok = sum == std::stoul(digits, nullptr, 16);
  r.clean_trailer = star + 3 == s.size() || s[star + 3] == ',';
  return r;
}

bool IsSentenceCause(const std::string& where) {
  return where != "fragment" && where != "message" && where.rfind("message type", 0) != 0;
}

}  // namespace

TEST_CASE("The sample is the one SOURCES.md describes") {
  CHECK(SampleLines().size() == 488);
}

TEST_CASE("Every line of the sample is accounted for exactly once") {
  const auto lines = SampleLines();
  const Outcome o = DecodeAll(lines);
  for (std::size_t i = 1; i <= lines.size(); ++i) {
    INFO("line " << i << ": " << lines[i - 1]);
    CHECK(o.uses.count(i) == 1);
    if (o.uses.count(i)) CHECK(o.uses.at(i) == 1);
  }
  CHECK(o.stats.ignored_lines == 0);
  CHECK(o.stats.lines == 488);
  CHECK(o.stats.rejected_lines == o.rejections.size());
  // Something of each supported type is in the file.
  for (const char* label : {"1", "2", "3", "5", "18", "19", "21", "24A", "24B", "27"}) {
    INFO("type " << label);
    CHECK(o.stats.decoded_by_type.count(label) == 1);
  }
}

TEST_CASE("Every line with a wrong checksum is rejected for its checksum") {
  const auto lines = SampleLines();
  const Outcome o = DecodeAll(lines);
  int wrong = 0;
  for (std::size_t i = 1; i <= lines.size(); ++i) {
    const Reading r = Read(lines[i - 1]);
    if (!r.encapsulated || !r.has_checksum || r.checksum_ok) continue;
    if (lines[i - 1][0] == '\\') continue;  // a tag block may be at fault first
    ++wrong;
    INFO("line " << i << ": " << lines[i - 1]);
    REQUIRE(o.causes.count(i) == 1);
    CHECK(o.causes.at(i) == std::vector<std::string>{"checksum"});
  }
  CHECK(wrong >= 7);  // SOURCES.md: "lines with bad or missing checksums"
}

TEST_CASE("Every clean sentence is used: only fragment or message problems can reject it") {
  const auto lines = SampleLines();
  const Outcome o = DecodeAll(lines);
  std::size_t clean = 0;
  for (std::size_t i = 1; i <= lines.size(); ++i) {
    const std::string& line = lines[i - 1];
    const Reading r = Read(line);
    if (line[0] == '\\' || !r.encapsulated || !r.checksum_ok || !r.clean_trailer) continue;
    // Structure as NMEA 0183 defines it for VDM/VDO, checked field by field.
    const std::string body = r.sentence.substr(1, r.sentence.find('*') - 1);
    std::vector<std::string> f;
    std::size_t start = 0;
    for (std::size_t comma; (comma = body.find(',', start)) != std::string::npos; start = comma + 1) {
      f.push_back(body.substr(start, comma - start));
    }
    f.push_back(body.substr(start));
    const auto digit = [](const std::string& s) { return s.size() == 1 && s[0] >= '1' && s[0] <= '9'; };
    const bool well_formed = f.size() == 7 && f[0].size() == 5 && (f[0].substr(2) == "VDM" || f[0].substr(2) == "VDO") &&
                             digit(f[1]) && digit(f[2]) && f[2] <= f[1] &&
                             (f[3].empty() || (f[3].size() == 1 && std::isdigit(static_cast<unsigned char>(f[3][0])))) &&
                             (f[4].empty() || f[4] == "A" || f[4] == "B" || f[4] == "1" || f[4] == "2") &&
                             !f[5].empty() && f[6].size() == 1 && f[6][0] >= '0' && f[6][0] <= '5';
    if (!well_formed) continue;
    ++clean;
    INFO("line " << i << ": " << line);
    if (o.causes.count(i)) {
      for (const auto& cause : o.causes.at(i)) CHECK_FALSE(IsSentenceCause(cause));
      if (f[1] == "1") CHECK(o.causes.at(i).front() != "fragment");
    }
  }
  CHECK(clean > 400);
}

TEST_CASE("Known lines of the sample decode as expected") {
  const auto lines = SampleLines();
  const Outcome o = DecodeAll(lines);
  std::map<std::vector<std::size_t>, const DecodedMessage*> by_lines;
  for (const auto& m : o.messages) by_lines[m.provenance.lines] = &m;
  const auto at = [&](std::vector<std::size_t> l) -> const DecodedMessage& {
    INFO("message on lines " << l.front());
    REQUIRE(by_lines.count(l) == 1);
    return *by_lines.at(l);
  };
  // Line 1: gpsd's documentation example.
  CHECK(HeaderOf(at({1}).message).mmsi == 371798000);
  // Lines 18-21: two type 5 messages interleaved across channels.
  CHECK(std::get<StaticVoyageData>(at({19, 20}).message).header.type == 5);
  CHECK(std::get<StaticVoyageData>(at({18, 21}).message).header.type == 5);
  // Lines 348-349: USCG receiver metadata, station and time.
  const auto& uscg = at({348, 349});
  CHECK(uscg.provenance.source == std::optional<std::string>("003669976"));
  CHECK(uscg.provenance.unix_time == std::optional<std::int64_t>(1272672016));
  // Line 356: ORBCOMM tag block.
  CHECK(at({356}).provenance.source == std::optional<std::string>("rORBCOMM104"));
  CHECK(at({356}).provenance.unix_time == std::optional<std::int64_t>(1418172113));
  // Lines 355 and 357: a tag-block group around another sentence.
  CHECK(at({355, 357}).provenance.unix_time == std::optional<std::int64_t>(1418169601));
  // Lines 453-454: the second tag block omits the station; still one message.
  CHECK(HeaderOf(at({453, 454}).message).mmsi == 366989380);
  // Own-ship reports.
  CHECK(at({253}).provenance.own_ship);
  // Line 465: fragment 2 with no fragment 1 before it.
  REQUIRE(o.causes.count(465) == 1);
  CHECK(o.causes.at(465) == std::vector<std::string>{"fragment"});
  // Non-AIS lines.
  for (std::size_t l : {442, 443, 446, 447, 450, 451, 457, 460, 477}) {
    INFO("line " << l);
    CHECK(o.causes.at(l) == std::vector<std::string>{"sentence"});
  }
}

TEST_CASE("Damaged copies of the sample never crash and stay accounted for") {
  const auto lines = SampleLines();
  std::mt19937 rng(20240607);
  std::vector<std::string> damaged;
  for (const auto& line : lines) {
    for (std::size_t cut = 0; cut < line.size(); cut += 3) damaged.push_back(line.substr(0, cut));
    std::string flipped = line;
    for (int k = 0; k < 3 && !flipped.empty(); ++k) {
      flipped[rng() % flipped.size()] = static_cast<char>(rng() % 256);
    }
    damaged.push_back(flipped);
  }
  std::vector<std::string> shuffled = lines;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  damaged.insert(damaged.end(), shuffled.begin(), shuffled.end());
  const Outcome o = DecodeAll(damaged);
  std::size_t accounted = o.stats.ignored_lines;
  for (const auto& [line, count] : o.uses) {
    CHECK(count == 1);
    ++accounted;
  }
  CHECK(accounted == damaged.size());
}

TEST_CASE("The sample becomes a consistent contact table") {
  const auto lines = SampleLines();
  const Outcome o = DecodeAll(lines);
  ContactTable table(LocalFrame({52.0, 4.5}));
  std::set<std::uint32_t> mmsis;
  for (const auto& m : o.messages) {
    table.Apply(m);
    mmsis.insert(HeaderOf(m.message).mmsi);
  }
  CHECK(table.size() == mmsis.size());
  std::size_t with_position = 0;
  for (const auto& c : table.Snapshot()) {
    if (!c.position_m) continue;
    ++with_position;
    CHECK(std::isfinite(c.position_m->x()));
    CHECK(std::isfinite(c.position_m->y()));
    REQUIRE(c.position_geo);
    CHECK(std::abs(c.position_geo->lat_deg) <= 90.0);
    if (c.course_rad) CHECK(std::abs(*c.course_rad) <= kPi + 1e-12);
  }
  CHECK(with_position > 50);
  // Names from static reports reach contacts that also send positions.
  const Contact* prins = table.Find(244710865);
  REQUIRE(prins);
  CHECK(prins->name == "PRINSES CHRISTINA");
}
