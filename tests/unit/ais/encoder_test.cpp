#include <catch2/catch.hpp>

#include "common/ais/decoder.hpp"
#include "common/ais/encoder.hpp"
#include "common/ais/message.hpp"
#include "decode_payload.hpp"

using namespace vfleet::ais;
using Catch::Matchers::WithinAbs;

namespace {

Message Decode(const std::string& armoured, int fill = 0) { return test::DecodePayload(armoured, fill); }

// A published payload decoded and encoded again: the same characters, the same fill bits.
template <typename T>
void CheckReencodes(const std::string& armoured, int fill = 0) {
  const Payload again = Encode(std::get<T>(Decode(armoured, fill)));
  CHECK(again.armoured == armoured);
  CHECK(again.fill_bits == fill);
}

}  // namespace

// The payloads are gpsd's published examples (the ones messages_test.cpp decodes): encoding what
// was decoded from a real transponder's bits must give those bits back.
TEST_CASE("Encoder: published class A position reports come back bit for bit") {
  CheckReencodes<ClassAPositionReport>("15RTgt0PAso;90TKcjM8h6g208CQ");  // turning fast to port
  CheckReencodes<ClassAPositionReport>("3819A5iu@00Oku:HqMljb9NJ0>`<");  // type 3, rate -11
}

TEST_CASE("Encoder: a published type 5 comes back field for field") {
  // Its transponder padded the texts with spaces, which the decoder drops; they go out padded
  // with '@', as ITU-R M.1371 asks, so only the padding differs.
  const std::string published = "55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp888888888880";
  const auto m = std::get<StaticVoyageData>(Decode(published, 2));
  const Payload p = Encode(m);
  CHECK(p.armoured.size() == published.size());
  CHECK(p.fill_bits == 2);
  const auto back = std::get<StaticVoyageData>(Decode(p.armoured, p.fill_bits));
  CHECK(back.header.mmsi == m.header.mmsi);
  CHECK(back.imo == m.imo);
  CHECK(back.callsign == m.callsign);
  CHECK(back.name == m.name);
  CHECK(back.ship_type == m.ship_type);
  CHECK(back.dimensions->to_bow_m == m.dimensions->to_bow_m);
  CHECK(back.dimensions->to_stern_m == m.dimensions->to_stern_m);
  CHECK(back.dimensions->to_port_m == m.dimensions->to_port_m);
  CHECK(back.dimensions->to_starboard_m == m.dimensions->to_starboard_m);
  CHECK(back.epfd == m.epfd);
  CHECK(back.eta.month == m.eta.month);
  CHECK(back.eta.day == m.eta.day);
  CHECK(back.eta.hour == m.eta.hour);
  CHECK(back.eta.minute == m.eta.minute);
  CHECK(back.draught_m == m.draught_m);
  CHECK(back.destination == m.destination);
  CHECK(back.dte == m.dte);
}

TEST_CASE("Encoder: published class B reports come back bit for bit") {
  CheckReencodes<ClassBPositionReport>("B52K>;h00Fc>jpUlNV@ikwpUoP06");
  CheckReencodes<ClassBStaticB>("H42O55lti4hhhilD3nink000?050");
  // Part A is sent here with its 8 spare bits (168, as ITU-R M.1371-5 has it); gpsd's sample
  // has 160. The name is what matters.
  const auto a = std::get<ClassBStaticA>(Decode("H42O55i18tMET00000000000000", 2));
  const Payload p = Encode(a);
  CHECK(p.armoured.size() * 6 - static_cast<std::size_t>(p.fill_bits) == 168);
  CHECK(std::get<ClassBStaticA>(Decode(p.armoured, p.fill_bits)).name == "PROGUY");
}

TEST_CASE("Encoder: unknown values go out as the not-available codes and decode as unknown") {
  ClassAPositionReport m;
  m.header = {1, 0, 227000001};
  const auto back = std::get<ClassAPositionReport>(Decode(Encode(m).armoured, Encode(m).fill_bits));
  CHECK_FALSE(back.speed_knots);
  CHECK_FALSE(back.position);
  CHECK_FALSE(back.course_compass_deg);
  CHECK_FALSE(back.heading_compass_deg);
  CHECK_FALSE(back.utc_second);
  CHECK(back.turn_kind == TurnKind::kNotAvailable);
  CHECK(back.raw.lon == 181 * 600000);
  CHECK(back.raw.lat == 91 * 600000);
}

TEST_CASE("Encoder: values are rounded to the message's resolution, text to six-bit upper case") {
  ClassBPositionReport m;
  m.header = {18, 0, 338000042};
  m.kinematics.speed_knots = 150.0;  // beyond the scale: "102.2 knots or more"
  m.kinematics.position = vfleet::GeoPoint{-33.8568, 151.21533};
  m.kinematics.course_compass_deg = -10.04;  // 349.96 -> 350.0
  m.kinematics.heading_compass_deg = 359.6;  // rounds to 360 -> 0
  const auto back = std::get<ClassBPositionReport>(Decode(Encode(m).armoured, Encode(m).fill_bits)).kinematics;
  CHECK(*back.speed_knots == 102.2);
  CHECK_THAT(back.position->lat_deg, WithinAbs(-33.8568, 1.0 / 600000));
  CHECK_THAT(back.position->lon_deg, WithinAbs(151.21533, 1.0 / 600000));
  CHECK_THAT(*back.course_compass_deg, WithinAbs(350.0, 1e-9));
  CHECK(*back.heading_compass_deg == 0);

  ClassBStaticA a;
  a.header = {24, 0, 338000042};
  a.name = "Sea~Gull";  // '~' has no six-bit code
  CHECK(std::get<ClassBStaticA>(Decode(Encode(a).armoured, Encode(a).fill_bits)).name == "SEA?GULL");
}

TEST_CASE("Encoder: sentences are checksummed, split at 60 characters, and a decoder takes them") {
  StaticVoyageData m;
  m.header = {5, 0, 227000007};
  m.callsign = "FABC";
  m.name = "SIM A 00007";
  m.destination = "BREST";
  m.dimensions = Dimensions{60, 40, 5, 5};
  m.draught_m = 4.5;
  const std::vector<std::string> sentences = ToSentences(Encode(m), 'B', 7);
  REQUIRE(sentences.size() == 2);
  CHECK(sentences[0].rfind("!AIVDM,2,1,7,B,", 0) == 0);
  CHECK(sentences[1].rfind("!AIVDM,2,2,7,B,", 0) == 0);
  Decoder decoder;
  CHECK(decoder.Feed(sentences[0], 1, 0).messages.empty());
  const FeedResult r = decoder.Feed(sentences[1], 2, 0);
  CHECK(r.rejections.empty());
  REQUIRE(r.messages.size() == 1);
  const auto& back = std::get<StaticVoyageData>(r.messages[0].message);
  CHECK(back.header.mmsi == 227000007);
  CHECK(back.name == "SIM A 00007");
  CHECK(back.callsign == "FABC");
  CHECK(back.destination == "BREST");
  CHECK(back.dimensions->length_m() == 100);
  CHECK_THAT(*back.draught_m, WithinAbs(4.5, 1e-9));
  CHECK(r.messages[0].provenance.channel == 'B');

  ClassAPositionReport short_one;
  short_one.header = {1, 0, 227000008};
  const std::vector<std::string> one = ToSentences(Encode(short_one));
  REQUIRE(one.size() == 1);
  CHECK(one[0].rfind("!AIVDM,1,1,,A,", 0) == 0);
}
