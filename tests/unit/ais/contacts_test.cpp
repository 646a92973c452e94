#include <catch2/catch.hpp>

#include <cmath>

#include "ais_test_support.hpp"
#include "common/ais/contacts.hpp"
#include "common/core/angles.hpp"

using namespace vfleet;
using namespace vfleet::ais;
using Catch::Matchers::WithinAbs;

namespace {

constexpr std::uint64_t kSecond = 1'000'000'000;
const GeoPoint kOrigin{43.0, 5.0};

DecodedMessage Decoded(const std::string& bits, std::uint64_t t, char channel = 'A') {
  DecodedMessage d{DecodeMessage(test::ToBits(bits)).value(), {}};
  d.provenance.received_ns = t;
  d.provenance.channel = channel;
  d.provenance.talker = "AI";
  d.provenance.lines = {1};
  return d;
}

std::string ClassA(std::uint32_t mmsi, double lat, double lon, int course_tenths, int speed_tenths,
                   int heading, int turn = -128) {
  test::Type1Fields f;
  f.mmsi = mmsi;
  f.lat = std::llround(lat * 600000);
  f.lon = std::llround(lon * 600000);
  f.course = course_tenths;
  f.speed = speed_tenths;
  f.heading = heading;
  f.turn = turn;
  f.status = 0;
  return test::Type1Bits(f);
}

}  // namespace

TEST_CASE("Contacts: a position report lands in the local frame") {
  ContactTable table{LocalFrame(kOrigin)};
  // 0.01 deg north and east of the origin.
  table.Apply(Decoded(ClassA(111, 43.01, 5.01, 900, 100, 45), 5 * kSecond));
  const Contact* c = table.Find(111);
  REQUIRE(c);
  CHECK(c->station_class == StationClass::kClassA);
  const Eigen::Vector2d expected = LocalFrame(kOrigin).ToLocal({43.01, 5.01});
  REQUIRE(c->position_m);
  CHECK_THAT(c->position_m->x(), WithinAbs(expected.x(), 1e-6));
  CHECK_THAT(c->position_m->y(), WithinAbs(expected.y(), 1e-6));
  // Roughly 813 m east and 1111 m north at this latitude.
  CHECK_THAT(c->position_m->x(), WithinAbs(815, 5));
  CHECK_THAT(c->position_m->y(), WithinAbs(1111, 5));
  CHECK_FALSE(c->stale);
  CHECK(c->last_position_ns == std::optional<std::uint64_t>(5 * kSecond));
}

TEST_CASE("Contacts: compass course and heading become math angles, speed m/s") {
  ContactTable table{LocalFrame(kOrigin)};
  // Course 90 (east) at 10 knots, heading 0 (north).
  table.Apply(Decoded(ClassA(222, 43.0, 5.0, 900, 100, 0), 0));
  const Contact* c = table.Find(222);
  REQUIRE(c->course_rad);
  CHECK_THAT(*c->course_rad, WithinAbs(0.0, 1e-12));
  CHECK_THAT(*c->heading_rad, WithinAbs(kPi / 2, 1e-12));
  CHECK_THAT(*c->speed_mps, WithinAbs(10 * 1852.0 / 3600.0, 1e-12));
  REQUIRE(c->velocity_mps);
  CHECK_THAT(c->velocity_mps->x(), WithinAbs(10 * 1852.0 / 3600.0, 1e-9));
  CHECK_THAT(c->velocity_mps->y(), WithinAbs(0.0, 1e-9));
  // Course 225 (south-west): -3/4 pi in the math frame.
  table.Apply(Decoded(ClassA(222, 43.0, 5.0, 2250, 100, 270), kSecond));
  CHECK_THAT(*table.Find(222)->course_rad, WithinAbs(-3 * kPi / 4, 1e-12));
  CHECK_THAT(*table.Find(222)->heading_rad, WithinAbs(kPi, 1e-12));
  CHECK(table.Find(222)->velocity_mps->x() < 0);
  CHECK(table.Find(222)->velocity_mps->y() < 0);
}

TEST_CASE("Contacts: a turn to starboard is clockwise, negative in the math frame") {
  ContactTable table{LocalFrame(kOrigin)};
  table.Apply(Decoded(ClassA(333, 43.0, 5.0, 0, 50, 0, 50), 0));
  const double deg_per_min = (50 / 4.733) * (50 / 4.733);
  CHECK_THAT(*table.Find(333)->turn_rate_rad_per_s, WithinAbs(-DegToRad(deg_per_min) / 60, 1e-12));
  table.Apply(Decoded(ClassA(333, 43.0, 5.0, 0, 50, 0, -50), kSecond));
  CHECK(*table.Find(333)->turn_rate_rad_per_s > 0);
  table.Apply(Decoded(ClassA(333, 43.0, 5.0, 0, 50, 0, 127), 2 * kSecond));  // no rate given
  CHECK_FALSE(table.Find(333)->turn_rate_rad_per_s);
}

TEST_CASE("Contacts: unknown values stay unknown, and a later report clears stale ones") {
  ContactTable table{LocalFrame(kOrigin)};
  table.Apply(Decoded(ClassA(444, 43.0, 5.0, 900, 100, 10), 0));
  REQUIRE(table.Find(444)->speed_mps);
  // Now speed, course and heading are "not available", and so is the position.
  test::Type1Fields f;
  f.mmsi = 444;
  table.Apply(Decoded(test::Type1Bits(f), kSecond));
  const Contact* c = table.Find(444);
  CHECK_FALSE(c->speed_mps);
  CHECK_FALSE(c->course_rad);
  CHECK_FALSE(c->heading_rad);
  CHECK_FALSE(c->velocity_mps);
  // The last known position is kept, with its own time.
  REQUIRE(c->position_m);
  CHECK(*c->last_position_ns == 0);
  CHECK(c->reports == 2);
}

TEST_CASE("Contacts: static and position reports merge per MMSI") {
  ContactTable table{LocalFrame(kOrigin)};
  test::Type5Fields s;
  s.mmsi = 555;
  s.name = "EVER DIADEM";
  s.callsign = "3FOF8";
  s.destination = "NEW YORK";
  s.imo = 9134270;
  s.ship_type = 70;
  s.bow = 225;
  s.stern = 70;
  s.port = 1;
  s.starboard = 31;
  s.draught = 122;
  table.Apply(Decoded(test::Type5Bits(s), 0));
  const Contact* only_static = table.Find(555);
  REQUIRE(only_static);
  CHECK(only_static->stale);  // no position yet
  CHECK_FALSE(only_static->position_m);
  table.Apply(Decoded(ClassA(555, 43.0, 5.0, 900, 100, 90), kSecond));
  const Contact* c = table.Find(555);
  CHECK(c->name == "EVER DIADEM");
  CHECK(c->callsign == "3FOF8");
  CHECK(c->destination == "NEW YORK");
  CHECK(c->imo == std::optional<std::uint32_t>(9134270));
  CHECK(c->ship_type == std::optional<std::uint8_t>(70));
  CHECK(c->dimensions->length_m() == 295);
  CHECK(c->dimensions->beam_m() == 32);
  CHECK_THAT(*c->draught_m, WithinAbs(12.2, 1e-9));
  CHECK(c->position_m);
  CHECK_FALSE(c->stale);
  CHECK(table.size() == 1);
}

TEST_CASE("Contacts: class B halves merge regardless of channel") {
  ContactTable table{LocalFrame(kOrigin)};
  table.Apply(Decoded(test::Type24ABits(666, "PROGUY"), 0, 'A'));
  table.Apply(Decoded(test::Type24BBits(666, 60, "TC6163", 0, 15, 0, 5), kSecond, 'B'));
  test::Type18Fields p;
  p.mmsi = 666;
  p.lat = 43 * 600000;
  p.lon = 5 * 600000;
  p.speed = 51;
  p.course = 349;
  table.Apply(Decoded(test::Type18Bits(p), 2 * kSecond, 'B'));
  const Contact* c = table.Find(666);
  CHECK(c->station_class == StationClass::kClassB);
  CHECK(c->name == "PROGUY");
  CHECK(c->callsign == "TC6163");
  CHECK(c->dimensions->length_m() == 15);
  CHECK_THAT(*c->speed_mps, WithinAbs(5.1 * 1852 / 3600, 1e-12));
  CHECK(c->channel == 'B');
}

TEST_CASE("Contacts: stale after the timeout, forgotten after the longer one") {
  ContactTableOptions options;
  options.stale_after_ns = 30 * kSecond;
  options.forget_after_ns = 60 * kSecond;
  ContactTable table{LocalFrame(kOrigin), options};
  table.Apply(Decoded(ClassA(777, 43.0, 5.0, 900, 100, 90), 100 * kSecond));
  CHECK(table.Age(130 * kSecond) == 0);
  CHECK_FALSE(table.Find(777)->stale);  // exactly 30 s: still fresh
  table.Age(131 * kSecond);
  CHECK(table.Find(777)->stale);
  // A static report alone does not make it fresh again.
  table.Apply(Decoded(test::Type24ABits(777, "NAME"), 140 * kSecond));
  table.Age(141 * kSecond);
  CHECK(table.Find(777)->stale);
  CHECK(table.Age(200 * kSecond) == 0);  // 60 s after the static report
  CHECK(table.Age(200 * kSecond + 1) == 1);
  CHECK_FALSE(table.Find(777));
  CHECK(table.size() == 0);
}

TEST_CASE("Contacts: a coarse long-range fix does not replace a fresh precise one") {
  ContactTable table{LocalFrame(kOrigin)};
  table.Apply(Decoded(ClassA(888, 43.0, 5.0, 900, 100, 90), 0));
  test::Type27Fields lr;
  lr.mmsi = 888;
  lr.lat = 43 * 600 + 6;  // 43.01
  lr.lon = 5 * 600;
  lr.speed = 3;
  lr.course = 10;
  table.Apply(Decoded(test::Type27Bits(lr), 10 * kSecond));
  CHECK(table.Find(888)->position_geo->lat_deg == 43.0);
  CHECK_FALSE(table.Find(888)->position_coarse);
  // Once the precise one is old, the coarse one is better than nothing.
  table.Apply(Decoded(test::Type27Bits(lr), 500 * kSecond));
  CHECK_THAT(table.Find(888)->position_geo->lat_deg, WithinAbs(43.01, 1e-12));
  CHECK(table.Find(888)->position_coarse);
  CHECK_THAT(*table.Find(888)->speed_mps, WithinAbs(3 * 1852.0 / 3600, 1e-12));
}

TEST_CASE("Contacts: own ship, source and aids to navigation") {
  ContactTable table{LocalFrame(kOrigin)};
  DecodedMessage own = Decoded(ClassA(999, 43.0, 5.0, 900, 100, 90), 0);
  own.provenance.own_ship = true;
  own.provenance.source = "rORBCOMM104";
  table.Apply(own);
  CHECK(table.Find(999)->own_ship);
  CHECK(table.Find(999)->source == std::optional<std::string>("rORBCOMM104"));
  const auto aton = test::BitWriter()
                        .U(21, 6).U(0, 2).U(992381250, 30).U(5, 5).Text("E2642 RT SAVUDRIJA", 20).U(1, 1)
                        .S(8094600, 28).S(27293957, 27).U(0, 9).U(2, 9).U(0, 6).U(1, 6).U(1, 4).U(12, 6)
                        .U(0, 1).U(224, 8).U(0, 1).U(1, 1).U(0, 1).U(0, 1)
                        .bits();
  table.Apply(Decoded(aton, 0));
  const Contact* a = table.Find(992381250);
  CHECK(a->station_class == StationClass::kAidToNavigation);
  CHECK(a->name == "E2642 RT SAVUDRIJA");
  CHECK(a->aid_type == std::optional<std::uint8_t>(5));
  CHECK(a->virtual_aid);
  CHECK(a->position_m);
  CHECK_FALSE(a->stale);
  const auto snapshot = table.Snapshot();
  REQUIRE(snapshot.size() == 2);
  CHECK(snapshot[0].mmsi == 999);  // ordered by MMSI
  CHECK(snapshot[1].mmsi == 992381250);
}

TEST_CASE("Contacts: inconsistent timeouts are a configuration error") {
  ContactTableOptions options;
  options.stale_after_ns = 10;
  options.forget_after_ns = 5;
  CHECK_THROWS_AS(ContactTable(LocalFrame(kOrigin), options), std::invalid_argument);
}
