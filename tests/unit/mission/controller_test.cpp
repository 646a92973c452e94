// The high-level controller: phases, transitions on conditions, actions, bindings.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/core/angles.hpp"
#include "common/mission/controller.hpp"
#include "common/mission/geometry.hpp"
#include "common/mission/mission_yaml.hpp"

namespace vfleet::mission {
namespace {

MissionController Make(const std::string& text) {
  Result<MissionSpec> m = ParseMission(YAML::Load(text), "");
  if (!m) FAIL(ToString(m.errors()));
  Result<MissionController> c = MissionController::Create(*m);
  if (!c) FAIL(ToString(c.errors()));
  return std::move(c).value();
}

Situation At(double t, double x, double y) {
  Situation s;
  s.t_s = t;
  s.position = {x, y};
  return s;
}

// `s` with own vessel making 1.5 m/s east, and one contact.
Situation EastboundWith(Situation s, ContactView v) {
  s.velocity = {1.5, 0};
  s.contacts.push_back(std::move(v));
  return s;
}

TEST_CASE("polygons: inside, and distance outside", "[mission][geometry]") {
  const Polygon square{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  CHECK(Inside(square, {0, 0}));
  CHECK_FALSE(Inside(square, {2, 0}));
  CHECK(DistanceOutside(square, {0, 0}) == 0);
  CHECK(DistanceOutside(square, {4, 0}) == Approx(3));
  CHECK(DistanceOutside(square, {4, 5}) == Approx(5));  // to the corner (1, 1)
}

TEST_CASE("a polygon that crosses itself or has no inside is named as such", "[mission][geometry]") {
  CHECK_FALSE(PolygonFault({{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  CHECK_FALSE(PolygonFault({{0, 0}, {10, 0}, {5, 5}, {10, 10}, {0, 10}}));  // concave
  CHECK_FALSE(PolygonFault({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}}));  // closed by repeating the first
  const auto bow_tie = PolygonFault({{0, 0}, {10, 10}, {10, 0}, {0, 10}});
  REQUIRE(bow_tie);
  CHECK_THAT(*bow_tie, Catch::Contains("its edges cross: [0] (0, 0) to [1] (10, 10) and [2] (10, 0) to [3] (0, 10)"));
  // The third edge back across the first.
  CHECK(PolygonFault({{0, 0}, {10, 0}, {10, 10}, {5, -5}}));
  const auto flat = PolygonFault({{0, 0}, {5, 5}, {10, 10}, {2, 2}});
  REQUIRE(flat);
  CHECK_THAT(*flat, Catch::Contains("encloses no area"));
}

TEST_CASE("closest approach: when and how close two vessels holding their velocities pass", "[mission][geometry]") {
  // Head-on along the x axis, 100 m apart, closing at 2 + 5 m/s, 3 m to one side.
  Approach a = ClosestApproach({0, 0}, {2, 0}, {100, 3}, {-5, 0});
  CHECK(a.in_s == Approx(100.0 / 7));
  CHECK(a.distance_m == Approx(3));
  // Drawing apart: closest now.
  a = ClosestApproach({0, 0}, {-1, 0}, {10, 0}, {1, 0});
  CHECK(a.in_s == 0);
  CHECK(a.distance_m == Approx(10));
  // Same velocity: the distance holds.
  a = ClosestApproach({0, 0}, {1, 1}, {0, 8}, {1, 1});
  CHECK(a.in_s == 0);
  CHECK(a.distance_m == Approx(8));
  // Crossing at right angles: the other, 50 m north of the crossing point, reaches it when the boat does.
  a = ClosestApproach({-50, 0}, {5, 0}, {0, 50}, {0, -5});
  CHECK(a.in_s == Approx(10));
  CHECK(a.distance_m == Approx(0).margin(1e-9));
}

TEST_CASE("a cpa condition switches before a fast contact arrives, not for one passing wide or moving away",
          "[mission][controller]") {
  MissionController c = Make(R"(
phases:
  - {name: transit, field: go_x, transitions: [{when: {cpa: {contact: ferry, within_m: 20, before_s: 30}}, goto: clear}]}
  - {name: clear, field: go_x}
)");
  const ContactView wide{"ferry", {300, 40}, kPi, 5.0};     // head-on but 40 m to the side
  const ContactView away{"ferry", {-30, 0}, kPi, 5.0};      // behind, going the other way
  const ContactView other{"dinghy", {150, 0}, kPi, 5.0};    // not the one the condition names
  const ContactView far{"ferry", {400, 5}, kPi, 5.0};       // head-on, 400 m: 61.5 s away
  const ContactView near{"ferry", {180, 5}, kPi, 5.0};      // head-on, 180 m: 27.7 s away
  CHECK(c.Step(EastboundWith(At(0, 0, 0), wide)).phase == "transit");
  CHECK(c.Step(EastboundWith(At(1, 0, 0), away)).phase == "transit");
  CHECK(c.Step(EastboundWith(At(2, 0, 0), other)).phase == "transit");
  CHECK(c.Step(EastboundWith(At(3, 0, 0), far)).phase == "transit");
  // The contact is still 180 m off: `within: 20` of its position would not hold for half a minute.
  CHECK(c.Step(EastboundWith(At(4, 0, 0), near)).phase == "clear");
}

TEST_CASE("a cpa condition predicts a fleet boat along its intent", "[mission][controller]") {
  MissionController c = Make(R"(
phases:
  - {name: transit, field: go_x, transitions: [{when: {cpa: {contact: m2, within_m: 20, before_s: 30}}, goto: clear}]}
  - {name: clear, field: go_x}
)");
  // 30 m ahead and 60 m to port, going north, away from own's track; its controller has turned
  // it south, to meet own in 20 s.
  ContactView turning{"m2", {30, 60}, kPi / 2, 3.0};
  CHECK(c.Step(EastboundWith(At(0, 0, 0), turning)).phase == "transit");
  turning.has_intent = true;
  turning.intent = {0, -3};
  CHECK(c.Step(EastboundWith(At(1, 0, 0), turning)).phase == "clear");
}

TEST_CASE("a dead_end condition fires for its kind once it has lasted for_s", "[mission][controller]") {
  MissionController c = Make(R"(
phases:
  - {name: go, field: go_x, transitions: [{when: {dead_end: {kind: stalled, for_s: 5}}, goto: around},
                                          {when: {dead_end: {kind: unavoidable}}, goto: all-stop}]}
  - {name: around, field: go_x, transitions: [{when: {dead_end: {}}, goto: all-stop}]}
  - {name: all-stop, field: go_x, stop_motor: true}
)");
  auto in = [](double t, DeadEndKind kind, double since) {
    Situation s = At(t, 0, 0);
    s.dead_end = {kind, since, "", ""};
    return s;
  };
  CHECK(c.Step(in(0, DeadEndKind::kNone, 0)).phase == "go");
  CHECK(c.Step(in(10, DeadEndKind::kStalled, 7)).phase == "go");         // 3 s of the 5
  CHECK(c.Step(in(11, DeadEndKind::kInIrons, 0)).phase == "go");         // another kind
  CHECK(c.Step(in(12, DeadEndKind::kStalled, 7)).phase == "around");     // 5 s
  CHECK(c.Step(in(13, DeadEndKind::kCircling, 13)).phase == "all-stop"); // any kind, at once
}

TEST_CASE("the first phase starts, and a waypoint reached moves to the next", "[mission][controller]") {
  MissionController c = Make(R"(
phases:
  - {name: out, field: go_x, transitions: [{when: {within: {x: 100, y: 0, radius_m: 5}}, goto: back}]}
  - {name: back, field: {rotate: {deg: 180, of: go_x}}}
)");
  Decision d = c.Step(At(0, 0, 0));
  CHECK(d.phase == "out");
  CHECK(d.phase_changed);
  CHECK(d.field->Evaluate({0, 0}).x() > 0);
  d = c.Step(At(1, 50, 0));
  CHECK(d.phase == "out");
  CHECK_FALSE(d.phase_changed);
  d = c.Step(At(2, 97, 1));
  CHECK(d.phase == "back");
  CHECK(d.phase_changed);
  CHECK(d.field->Evaluate({0, 0}).x() < 0);
}

TEST_CASE("a chain of conditions true at once shows every phase for a tick, the first one too", "[mission][controller]") {
  MissionController c = Make(R"(
phases:
  - {name: a, field: go_x, transitions: [{when: {within: {x: 0, y: 0, radius_m: 10}}, goto: b}]}
  - {name: b, field: go_x, transitions: [{when: {within: {x: 0, y: 0, radius_m: 10}}, goto: c}]}
  - {name: c, field: go_x}
)");
  for (const char* phase : {"a", "b", "c", "c"}) {
    const Decision d = c.Step(At(0, 0, 0));
    CHECK(d.phase == phase);
  }
}

TEST_CASE("time in phase counts from the phase's own start", "[mission][controller]") {
  MissionController c = Make(R"(
phases:
  - {name: a, field: go_x, transitions: [{when: {time_in_phase_s: 10}, goto: b}]}
  - {name: b, field: go_x, transitions: [{when: {time_in_phase_s: 10}, goto: c}]}
  - {name: c, field: go_x}
)");
  CHECK(c.Step(At(100, 0, 0)).phase == "a");
  CHECK(c.Step(At(109.9, 0, 0)).phase == "a");
  CHECK(c.Step(At(110, 0, 0)).phase == "b");
  CHECK(c.Step(At(119, 0, 0)).phase == "b");
  CHECK(c.Step(At(120.5, 0, 0)).phase == "c");
}

TEST_CASE("a contact entering a polygon switches phase: the binding takes its course", "[mission][controller]") {
  MissionController c = Make(R"(
phases:
  - name: hold
    field: go_x
    transitions:
      - when: {contact_in_polygon: {contact: zodiac, polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]]}}
        goto: leave
  - name: leave
    bind: {escape: {course_of: zodiac, offset_deg: 90}}
    field: {rotate: {deg: $escape, of: go_x}}
)");
  Situation s = At(0, 0, 0);
  s.contacts.push_back({"zodiac", {-150, 0}, 0.0, 3.0});  // outside, heading east
  s.contacts.push_back({"buoy", {0, 10}, 0.0, 0.0});      // inside, but not the one watched
  CHECK(c.Step(s).phase == "hold");
  s.t_s = 10;
  s.contacts[0].position = {-90, 0};
  const Decision d = c.Step(s);
  CHECK(d.phase == "leave");
  // Course 0 (east) + 90 degrees: the line leads north, across the zodiac's path.
  const Eigen::Vector2d v = d.field->Evaluate({0, 0});
  CHECK(std::atan2(v.y(), v.x()) == Approx(kPi / 2));
  REQUIRE_FALSE(d.notes.empty());
}

TEST_CASE("a stop-motor action fires once and holds: operator commands move on", "[mission][controller]") {
  MissionController c = Make(R"(
phases:
  - name: run
    field: go_x
    transitions:
      - when: {outside_polygon_by: {polygon: [[0, 0], [10, 0], [10, 10], [0, 10]], distance_m: 100}}
        stop_motor: true
      - when: {operator: resume}
        goto: next
  - {name: next, field: go_x}
)");
  CHECK_FALSE(c.Step(At(0, 5, 5)).stop_motor);
  CHECK_FALSE(c.Step(At(1, 50, 5)).stop_motor);
  CHECK(c.Step(At(2, 111, 5)).stop_motor);
  CHECK(c.Step(At(3, 5, 5)).stop_motor);  // stays stopped in this phase
  Situation s = At(4, 5, 5);
  s.operator_commands = {"resume"};
  const Decision d = c.Step(s);
  CHECK(d.phase == "next");
  CHECK_FALSE(d.stop_motor);
}

TEST_CASE("a binding whose contact is unknown keeps the placeholder and says so", "[mission][controller]") {
  MissionController c = Make(R"(
phases:
  - name: only
    bind: {a: {bearing_to: ghost}}
    field: {rotate: {deg: $a, of: go_x}}
)");
  const Decision d = c.Step(At(0, 0, 0));
  REQUIRE(d.notes.size() == 1);
  CHECK_THAT(d.notes[0], Catch::Contains("ghost"));
  CHECK(d.field->Evaluate({0, 0}).x() == Approx(10));  // deg placeholder 0
}

}  // namespace
}  // namespace vfleet::mission
