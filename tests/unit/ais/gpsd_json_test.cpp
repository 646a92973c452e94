#include <catch2/catch.hpp>

#include "ais_test_support.hpp"
#include "services/ais/gpsd_json.hpp"

using namespace vfleet::ais;
using namespace vfleet::ais_cli;

namespace {

DecodedMessage Decoded(const std::string& bits, char channel = 'A') {
  DecodedMessage d{DecodeMessage(test::ToBits(bits)).value(), {}};
  d.provenance.channel = channel;
  d.provenance.lines = {4, 5};
  d.provenance.talker = "AI";
  return d;
}

Json Convert(const std::string& bits, GpsdJsonOptions options = {}) {
  GpsdJsonWriter writer(options);
  auto j = writer.Convert(Decoded(bits));
  REQUIRE(j);
  return *j;
}

std::vector<std::string> Keys(const Json& j) {
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  return keys;
}

}  // namespace

TEST_CASE("gpsd JSON: header and field order of a class A report") {
  const Json j = Convert(test::Type1Bits({}));
  CHECK(Keys(j) == std::vector<std::string>{"class", "type", "repeat", "mmsi", "scaled", "status",
                                            "status_text", "turn", "speed", "accuracy", "lon", "lat",
                                            "course", "heading", "second", "maneuver", "raim", "radio"});
  CHECK(j["class"] == "AIS");
  CHECK(j["scaled"] == true);
}

TEST_CASE("gpsd JSON: 'not available' is shown the gpsd way") {
  const Json j = Convert(test::Type1Bits({}));
  CHECK(j["turn"] == "nan");
  CHECK(j["speed"] == "nan");
  CHECK(j["lat"] == 91.0);
  CHECK(j["lon"] == 181.0);
  CHECK(j["course"] == 360.0);
  CHECK(j["heading"] == 511);
  CHECK(j["second"] == 60);
  CHECK(j["status_text"] == "Not defined");
  test::Type1Fields f;
  f.speed = 1022;
  f.turn = -127;
  CHECK(Convert(test::Type1Bits(f))["speed"] == "fast");
  CHECK(Convert(test::Type1Bits(f))["turn"] == "fastleft");
  f.turn = 127;
  CHECK(Convert(test::Type1Bits(f))["turn"] == "fastright");
}

TEST_CASE("gpsd JSON: scaled values are rounded as gpsd prints them") {
  test::Type1Fields f;
  f.lat = 29028998;  // 48.3816633... deg
  f.lon = -74037230;
  f.speed = 123;
  f.course = 2240;
  f.turn = -11;  // (11 / 4.733)^2 = 5.40 deg/min
  const Json j = Convert(test::Type1Bits(f));
  CHECK(j["lat"] == 48.381663);
  CHECK(j["lon"] == -123.395383);
  CHECK(j["speed"] == 12.3);
  CHECK(j["course"] == 224.0);
  // gpsd squares the indicator value and so prints the magnitude only.
  CHECK(j["turn"] == 5.0);
  GpsdJsonOptions signed_turn;
  signed_turn.signed_turn = true;
  CHECK(Convert(test::Type1Bits(f), signed_turn)["turn"] == -5.0);
  // printf's rounding of the binary value, as gpsd's "%.2f": 2.675 is 2.67499999...
  CHECK(Rounded(2.675, 2) == 2.67);
  CHECK(Rounded(-0.04, 1) == -0.0);
}

TEST_CASE("gpsd JSON: type 5 ETA, draught and unknown IMO") {
  test::Type5Fields f;
  f.month = 5;
  f.day = 15;
  f.hour = 14;
  f.minute = 0;
  f.draught = 122;
  f.dte = 0;
  f.name = "EVER DIADEM";
  const Json j = Convert(test::Type5Bits(f));
  CHECK(j["eta"] == "05-15T14:00Z");
  CHECK(j["draught"] == 12.2);
  CHECK(j["imo"] == 0);
  CHECK(j["dte"] == 0);
  CHECK(j["shipname"] == "EVER DIADEM");
  CHECK(j["shiptype_text"] == "Not available");
  CHECK(j["to_bow"] == 0);
  CHECK(Convert(test::Type5Bits({}))["eta"] == "00-00T24:60Z");
}

TEST_CASE("gpsd JSON: class B speed 102.3 is a number, type 27 is coarse") {
  const Json b = Convert(test::Type18Bits({}));
  CHECK(b["speed"] == 102.3);
  CHECK(b["cs"] == true);
  CHECK(Keys(b).back() == "radio");
  test::Type27Fields f;
  f.lat = 36098;  // 60.163333 deg
  f.lon = -29;    // -0.048 deg
  f.status = 5;
  f.speed = 1;
  f.course = 30;
  const Json lr = Convert(test::Type27Bits(f));
  CHECK(lr["lat"] == 60.2);
  CHECK(lr["lon"] == -0.0);
  CHECK(lr["status"] == "Moored");
  CHECK(lr["speed"] == 1);
  CHECK(lr["course"] == 30);
  CHECK(lr["gnss"] == true);
}

TEST_CASE("gpsd JSON: type 24 halves merge like gpsdecode's") {
  GpsdJsonWriter writer;
  CHECK_FALSE(writer.Convert(Decoded(test::Type24ABits(271041815, "PROGUY"))));
  const auto merged = writer.Convert(Decoded(test::Type24BBits(271041815, 60, "TC6163", 0, 15, 0, 5)));
  REQUIRE(merged);
  CHECK((*merged)["shipname"] == "PROGUY");
  CHECK((*merged)["callsign"] == "TC6163");
  CHECK((*merged)["to_stern"] == 15);
  CHECK_FALSE(merged->contains("part"));
  // One A serves one B.
  CHECK_FALSE(writer.Convert(Decoded(test::Type24BBits(271041815, 60, "TC6163", 0, 15, 0, 5))));
  // Halves heard on different channels are not paired (gpsd keeps a queue per channel).
  CHECK_FALSE(writer.Convert(Decoded(test::Type24ABits(5, "ALPHA"), 'A')));
  CHECK_FALSE(writer.Convert(Decoded(test::Type24BBits(5, 37, "X", 1, 1, 1, 1), 'B')));
  CHECK_FALSE(writer.Convert(Decoded(test::Type24ABits(6, "BRAVO"), '2')));
  CHECK(writer.Convert(Decoded(test::Type24BBits(6, 37, "X", 1, 1, 1, 1), 'B')));
}

TEST_CASE("gpsd JSON: split mode prints lone halves with their part") {
  GpsdJsonOptions options;
  options.type24 = Type24Mode::kSplit;
  GpsdJsonWriter writer(options);
  const auto a = writer.Convert(Decoded(test::Type24ABits(7, "SOLO")));
  REQUIRE(a);
  CHECK((*a)["part"] == "A");
  CHECK((*a)["shipname"] == "SOLO");
  const auto b = writer.Convert(Decoded(test::Type24BBits(8, 52, "TUG", 1, 2, 3, 4)));
  REQUIRE(b);
  CHECK((*b)["part"] == "B");
  CHECK_FALSE(b->contains("shipname"));
  CHECK((*b)["shiptype_text"] == "Tug");
  // The 7-character legacy reading: "ABC", then model 7 and serial 12345 read as text.
  CHECK((*b)["vendorid"] == "ABC\\C");
  CHECK((*b)["model"] == 7);
  CHECK((*b)["serial"] == 12345);
}

TEST_CASE("gpsd JSON: only the 8 latest part A names are remembered") {
  GpsdJsonWriter writer;
  for (std::uint32_t mmsi = 1; mmsi <= 9; ++mmsi) {
    CHECK_FALSE(writer.Convert(Decoded(test::Type24ABits(mmsi, "N"))));
  }
  CHECK_FALSE(writer.Convert(Decoded(test::Type24BBits(1, 0, "", 1, 1, 1, 1))));
  CHECK(writer.Convert(Decoded(test::Type24BBits(2, 0, "", 1, 1, 1, 1))));
}

TEST_CASE("gpsd JSON: the origin object is added on request") {
  GpsdJsonOptions options;
  options.origin = true;
  const Json j = Convert(test::Type1Bits({}), options);
  REQUIRE(j.contains("origin"));
  CHECK(j["origin"]["lines"] == Json::array({4, 5}));
  CHECK(j["origin"]["channel"] == "A");
  CHECK(j["origin"]["source"].is_null());
  CHECK_FALSE(Convert(test::Type1Bits({})).contains("origin"));
}
