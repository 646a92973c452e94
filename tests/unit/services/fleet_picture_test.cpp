// vfleet-view's picture: what the API tells of the messages it was fed, and the field of a boat
// evaluated from its mission where its status says it stands.
#include <catch2/catch.hpp>

#include <cmath>

#include <yaml-cpp/yaml.h>

#include "common/mission/mission_yaml.hpp"
#include "services/view/fleet_picture.hpp"

using namespace vfleet;
using nlohmann::json;

namespace {

const Clock::TimePoint kNow{};

msgs::VehicleState State(const std::string& id, double x, double y, vehicle::VesselKind kind = vehicle::VesselKind::kMotorboat) {
  msgs::VehicleState s;
  s.vehicle_id = id;
  s.kind = kind;
  s.x_m = x;
  s.y_m = y;
  s.vx_mps = 3;
  s.vy_mps = 4;
  return s;
}

msgs::FleetState Fleet(std::uint64_t step, std::vector<msgs::VehicleState> states) {
  msgs::FleetState f;
  f.step = step;
  f.stamp_ns = step * 100'000'000ULL;
  for (auto& s : states) s.stamp_ns = f.stamp_ns;
  f.states = std::move(states);
  return f;
}

msgs::Contact Contact(const std::string& id, double x, double y, msgs::ContactSource source = msgs::ContactSource::kScripted) {
  msgs::Contact c;
  c.contact_id = id;
  c.source = source;
  c.x_m = x;
  c.y_m = y;
  return c;
}

msgs::ContactList List(std::uint64_t step, std::uint16_t page, std::uint16_t pages, std::vector<msgs::Contact> contacts) {
  msgs::ContactList l;
  l.source_id = "ais";
  l.step = step;
  l.stamp_ns = step * 100'000'000ULL;
  l.page = page;
  l.pages = pages;
  l.contacts = std::move(contacts);
  return l;
}

// Phase 0 goes east; phase 1 goes east and keeps well clear of contacts within 50 m.
msgs::Mission Mission(const std::string& id, std::uint32_t revision) {
  auto spec = mission::ParseMission(YAML::Load(R"(
name: east
phases:
  - name: plain
    field: go_x
    transitions: [{when: {within: {x: 500, y: 0, radius_m: 20}}, goto: avoiding}]
  - name: avoiding
    field: {add: [go_x, {repel_contacts: {k: 1000, range_m: 50}}]}
)"),
                                    "test");
  REQUIRE(spec);
  return msgs::Mission{id, revision, *spec, {}};
}

msgs::BoatStatus Status(const std::string& id, std::uint32_t revision, std::uint32_t phase) {
  msgs::BoatStatus s;
  s.vehicle_id = id;
  s.mission_revision = revision;
  s.mission_name = "east";
  s.phase = phase == 0 ? "plain" : "avoiding";
  s.phase_index = phase;
  s.mode = msgs::BoatMode::kAuto;
  return s;
}

}  // namespace

TEST_CASE("the view's fleet: boats with their statuses, contacts of the latest step, the fleet's own left out",
          "[services][view]") {
  view::FleetPicture p("live", std::nullopt);
  p.OnFleetState(Fleet(10, {State("m1", 1, 2), State("s1", 5, 6, vehicle::VesselKind::kSailboat)}), kNow);
  p.OnStatus(Status("m1", 3, 0), kNow);
  p.OnContacts(List(10, 0, 2, {Contact("zodiac", 9, 9), Contact("s1", 5, 6, msgs::ContactSource::kAis)}), kNow);
  p.OnContacts(List(10, 1, 2, {Contact("244660000", 20, 0, msgs::ContactSource::kAis)}), kNow);
  json f = p.Fleet(kNow);
  CHECK(f["t_s"].get<double>() == Approx(1.0));
  REQUIRE(f["boats"].size() == 2);
  CHECK(f["boats"][0]["id"] == "m1");
  CHECK(f["boats"][0]["revision"] == 3);
  CHECK(f["boats"][0]["mode"] == "auto");
  CHECK(f["boats"][0]["speed_mps"].get<double>() == Approx(5.0));
  CHECK(f["boats"][1]["kind"] == "sailboat");
  CHECK(f["boats"][1]["mode"] == "idle");  // no status heard
  REQUIRE(f["contacts"].size() == 2);      // s1 is a boat, drawn as one
  CHECK(f["contacts"][0]["id"] == "zodiac");
  CHECK(f["contacts"][1]["mmsi"] == "244660000");
  CHECK(f["contacts"][0]["mmsi"] == "");

  // A new step, whole in one page, replaces the old step's pages; an older page is ignored.
  p.OnContacts(List(11, 0, 1, {Contact("zodiac", 10, 9)}), kNow);
  p.OnContacts(List(10, 1, 2, {Contact("late", 0, 0)}), kNow);
  f = p.Fleet(kNow);
  REQUIRE(f["contacts"].size() == 1);
  CHECK(f["contacts"][0]["x_m"].get<double>() == 10);
  // The first page of a step in two pages: the last whole step is drawn until the second comes.
  p.OnContacts(List(12, 0, 2, {Contact("zodiac", 11, 9)}), kNow);
  CHECK(p.Fleet(kNow)["contacts"][0]["x_m"].get<double>() == 10);
  p.OnContacts(List(12, 1, 2, {Contact("244660000", 21, 0, msgs::ContactSource::kAis)}), kNow);
  f = p.Fleet(kNow);
  REQUIRE(f["contacts"].size() == 2);
  CHECK(f["contacts"][0]["x_m"].get<double>() == 11);

  // A broadcaster gone quiet for more than kQuietListS of simulated time: its contacts are stale.
  CHECK_FALSE(p.Fleet(kNow)["contacts"][0]["stale"].get<bool>());
  p.OnFleetState(Fleet(12 + 101, {State("m1", 1, 2)}), kNow);
  CHECK(p.Fleet(kNow)["contacts"][0]["stale"].get<bool>());

  // A restarted physics's history does not take the picture back in time.
  p.OnFleetState(Fleet(3, {State("m1", 0, 0)}), kNow);
  CHECK(p.Fleet(kNow)["step"] == 113);
}

TEST_CASE("the view's events: a sequence from 1, asked for after a given one", "[services][view]") {
  view::FleetPicture p("live", std::nullopt);
  for (int i = 0; i < 3; ++i) {
    msgs::Event e;
    e.kind = msgs::EventKind::kPhaseChange;
    e.subject = "m" + std::to_string(i);
    e.x_m = i;
    e.y_m = 1;
    p.OnEvent(e);
  }
  json all = p.Events(0);
  REQUIRE(all["events"].size() == 3);
  CHECK(all["next"] == 3);
  CHECK(all["events"][0]["seq"] == 1);
  CHECK(all["events"][0]["kind"] == "phase_change");
  json later = p.Events(2);
  REQUIRE(later["events"].size() == 1);
  CHECK(later["events"][0]["subject"] == "m2");
}

TEST_CASE("the view's field of a boat: its mission's phase where its status stands, with the contacts it sees",
          "[services][view]") {
  view::FleetPicture p("live", std::nullopt);
  p.OnFleetState(Fleet(1, {State("m1", 0, 0)}), kNow);
  CHECK_FALSE(p.Field("m1", 100, 5));  // no mission heard
  CHECK_FALSE(p.Field("nobody", 100, 5));
  p.OnMission(Mission("m1", 2));
  p.OnStatus(Status("m1", 2, 0), kNow);
  p.OnContacts(List(1, 0, 1, {Contact("rock", 10, 0)}), kNow);

  auto plain = p.Field("m1", 100, 5);
  REQUIRE(plain);
  CHECK((*plain)["phase"] == "plain");
  REQUIRE((*plain)["samples"].size() == 25);
  for (const auto& s : (*plain)["samples"]) {  // go_x: east everywhere
    CHECK(s[2].get<double>() > 0);
    CHECK(s[3].get<double>() == Approx(0).margin(1e-12));
  }
  CHECK((*plain)["samples"][0][0].get<double>() == Approx(-50));
  CHECK((*plain)["samples"][24][1].get<double>() == Approx(50));
  CHECK((*plain)["no_go"].is_null());

  // The status says phase 1: the repulsion of the rock at (10, 0) shows in the field.
  p.OnStatus(Status("m1", 2, 1), kNow);
  auto avoiding = p.Field("m1", 40, 5);
  REQUIRE(avoiding);
  CHECK((*avoiding)["phase"] == "avoiding");
  bool pushed_back = false;
  for (const auto& s : (*avoiding)["samples"]) {
    if (std::hypot(s[0].get<double>() - 10, s[1].get<double>()) < 11 && s[0].get<double>() < 10 && s[2].get<double>() < 0) {
      pushed_back = true;  // just west of the rock the field points west
    }
  }
  CHECK(pushed_back);

  // Lists that say the boats hear only within 5 m: the rock 10 m off is not in m1's picture,
  // without any scenario to tell the view so.
  msgs::ContactList ranged = List(1, 0, 1, {Contact("rock", 10, 0)});
  ranged.range_m = 5;
  p.OnContacts(ranged, kNow);
  auto out_of_range = p.Field("m1", 40, 5);
  REQUIRE(out_of_range);
  for (const auto& s : (*out_of_range)["samples"]) CHECK(s[2].get<double>() > 0);  // go_x alone
  p.OnContacts(List(2, 0, 1, {Contact("rock", 10, 0)}), kNow);  // no range again

  // A status of another revision than the missions heard: the view does not guess.
  p.OnStatus(Status("m1", 1, 0), kNow);
  CHECK_FALSE(p.Field("m1", 100, 5));
  CHECK_FALSE(p.Mission("m1"));
  // Once that revision is heard, it is the one shown: the one the boat runs.
  p.OnMission(Mission("m1", 1));
  REQUIRE(p.Field("m1", 100, 5));
  CHECK((*p.Mission("m1"))["revision"] == 1);
  p.OnStatus(Status("m1", 2, 0), kNow);
  auto m = p.Mission("m1");
  REQUIRE(m);
  CHECK((*m)["revision"] == 2);
  REQUIRE((*m)["circles"].size() == 1);
  CHECK((*m)["circles"][0]["radius_m"] == 20);
  // A newer revision that the boat refuses (its status keeps naming 2) changes nothing shown.
  p.OnMission(Mission("m1", 7));
  msgs::BoatStatus refused = Status("m1", 2, 0);
  refused.rejected_revision = 7;
  p.OnStatus(refused, kNow);
  CHECK((*p.Mission("m1"))["revision"] == 2);
  CHECK(p.Field("m1", 100, 5));
}
