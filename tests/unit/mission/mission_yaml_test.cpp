// Mission files: the format, its errors (with paths), and the wire checks a boat makes.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/mission/mission_yaml.hpp"
#include "common/mission/validate_mission.hpp"

namespace vfleet::mission {
namespace {

Result<MissionSpec> Parse(const std::string& text) { return ParseMission(YAML::Load(text), ""); }

const char* kGood = R"(
name: leave-square
phases:
  - name: hold
    field: {add: [{repel_contacts: {k: 100, range_m: 150}}, {scale: {k: 50, of: {attract_circle: {rho: 0.5, r0: 1}}}}]}
    transitions:
      - when: {contact_in_polygon: {contact: zodiac, polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]]}}
        goto: leave
      - when: {time_in_phase_s: 600}
        goto: leave
  - name: leave
    bind: {escape_deg: {course_of: zodiac, offset_deg: 90}}
    field: {rotate: {deg: $escape_deg, of: {add: [attract_line, go_x]}}}
    transitions:
      - when: {outside_polygon_by: {polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]], distance_m: 100}}
        goto: done
  - name: done
    stop_motor: true
    field: go_x
)";

TEST_CASE("a mission file becomes phases, transitions and bindings", "[mission][yaml]") {
  const Result<MissionSpec> m = Parse(kGood);
  if (!m) FAIL(ToString(m.errors()));
  REQUIRE(m->phases.size() == 3);
  CHECK(m->name == "leave-square");
  CHECK(m->phases[0].transitions.size() == 2);
  CHECK(m->phases[0].transitions[0].condition == ConditionKind::kContactInPolygon);
  CHECK(m->phases[0].transitions[0].contact_id == "zodiac");
  CHECK(m->phases[0].transitions[0].polygon.size() == 4);
  CHECK(m->phases[0].transitions[1].seconds == 600);
  REQUIRE(m->phases[1].bindings.size() == 1);
  CHECK(m->phases[1].bindings[0].kind == BindingKind::kContactCourseDeg);
  CHECK(m->phases[1].bindings[0].node == 0);   // the rotate is the root of that tree
  CHECK(m->phases[1].bindings[0].param == 0);  // its deg
  CHECK(m->phases[1].bindings[0].offset_deg == 90);
  CHECK(m->phases[2].stop_motor);
  CHECK(ValidateMission(*m).empty());
}

struct Bad {
  const char* text;
  const char* where;
  const char* what;
};

const Bad kBad[] = {
    {"phases: []", "phases", "one or more phases"},
    {"name: x", "phases", "one or more phases"},
    {"phases: [{name: a}]", "phases[0].field", "missing"},
    {"phases: [{name: a, field: wobble}]", "phases[0].field", "unknown field 'wobble'"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {time_in_phase_s: 5}, goto: b}]}]", "phases[0].transitions[0].goto", "unknown phase 'b'"},
    {"phases: [{name: a, field: go_x}, {name: a, field: go_x}]", "phases[1].name", "duplicate phase name"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {hovering: 1}, goto: a}]}]", "phases[0].transitions[0].when.hovering", "unknown condition"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {cpa: {within_m: 20}}, goto: a}]}]", "phases[0].transitions[0].when.cpa.before_s", "missing"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {cpa: {within_m: 0, before_s: 30}}, goto: a}]}]", "phases[0].transitions[0].when.cpa.within_m", "must be > 0"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {cpa: {within_m: 20, before_s: -1}}, goto: a}]}]", "phases[0].transitions[0].when.cpa.before_s", "must be in"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {cpa: {within_m: 20, before_s: 5, at: 1}}, goto: a}]}]", "phases[0].transitions[0].when.cpa.at", "unknown key 'at'"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {within: {x: 0, y: 0}}, goto: a}]}]", "phases[0].transitions[0].when.within.radius_m", "missing"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {dead_end: {kind: stuck}}, goto: a}]}]", "phases[0].transitions[0].when.dead_end.kind", "unknown dead end 'stuck' (expected vanishing_field, stalled"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {dead_end: {for_s: -2}}, goto: a}]}]", "phases[0].transitions[0].when.dead_end.for_s", "must be in [0, 3600] s"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {dead_end: {for: 2}}, goto: a}]}]", "phases[0].transitions[0].when.dead_end.for", "unknown key 'for'"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {time_in_phase_s: 5}}]}]", "phases[0].transitions[0]", "does nothing"},
    {"phases: [{name: a, field: {rotate: {deg: $nope, of: go_x}}}]", "phases[0].field.rotate.deg", "not bound"},
    {"phases: [{name: a, colour: red, field: go_x}]", "phases[0].colour", "unknown key 'colour'"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {contact_in_polygon: {polygon: [[0, 0], [1, 1]]}}, goto: a}]}]",
     "phases[0].transitions[0].when.contact_in_polygon.polygon", "3 to"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {outside_polygon_by: {distance_m: 5, polygon: [[0, 0], [10, 10], [10, 0], [0, 10]]}}, goto: a}]}]",
     "phases[0].transitions[0].when.outside_polygon_by.polygon", "its edges cross: [0] (0, 0) to [1] (10, 10) and [2] (10, 0) to [3] (0, 10)"},
    {"phases: [{name: a, field: go_x, transitions: [{when: {contact_in_polygon: {polygon: [[0, 0], [5, 5], [10, 10]]}}, goto: a}]}]",
     "phases[0].transitions[0].when.contact_in_polygon.polygon", "encloses no area: its vertices are on one line"},
    {"phases: [{name: a, bind: {escape: {course_of: zodiac}}, field: go_x}]", "phases[0].bind.escape",
     "bound but not used: the phase's field has no $escape"},
    {"phases: [{name: \"a\\0x\", field: go_x}]", "phases[0].name", "contains a control character (code 0 at position 1)"},
    {"{name: \"east\\tbound\", phases: [{name: a, field: go_x}]}", "name", "contains a control character (code 9"},
};

TEST_CASE("malformed missions are refused with the path of the mistake", "[mission][yaml][errors]") {
  for (const Bad& b : kBad) {
    INFO(b.text);
    const Result<MissionSpec> m = Parse(b.text);
    REQUIRE_FALSE(m.ok());
    INFO(ToString(m.errors()));
    bool found = false;
    for (const auto& e : m.errors()) found = found || (e.where == b.where && e.message.find(b.what) != std::string::npos);
    CHECK(found);
  }
}

TEST_CASE("what the checks find in a file is reported with the file's line", "[mission][yaml][errors]") {
  const Result<MissionSpec> m = Parse(R"(name: lines
phases:
  - name: a
    field: go_x
    transitions:
      - when: {within: {x: 0, y: 0, radius_m: -3}}
        goto: b
)");
  REQUIRE_FALSE(m.ok());
  const std::string all = ToString(m.errors());
  CHECK_THAT(all, Catch::Contains("phases[0].transitions[0].when.within.radius_m: must be > 0 (line 6)"));
  CHECK_THAT(all, Catch::Contains("phases[0].transitions[0].goto: unknown phase 'b' (line 6)"));
}

TEST_CASE("phases that hand over at once, round to where they began, are refused at the closing transition",
          "[mission][validate]") {
  const auto errors_of = [](const std::string& text) { return ToString(Parse(text).errors()); };
  // Back to itself at once.
  CHECK_THAT(errors_of(R"(name: m
phases:
  - {name: run, field: go_x, transitions: [{when: {within: {x: 0, y: 0, radius_m: 5}}, goto: run}, {when: {time_in_phase_s: 0}, goto: run}]}
)"),
             Catch::Contains("phases[0].transitions[1]: goes back to its own phase on time_in_phase_s: 0"));
  // A round of three, closed by the last phase's transition.
  CHECK_THAT(errors_of(R"(name: m
phases:
  - {name: a, field: go_x, transitions: [{when: {time_in_phase_s: 0}, goto: b}]}
  - {name: b, field: go_x, transitions: [{when: {time_in_phase_s: 60}, goto: a}, {when: {time_in_phase_s: 0}, goto: c}]}
  - {name: c, field: go_x, transitions: [{when: {time_in_phase_s: 0}, goto: a}]}
)"),
             Catch::Contains("phases[2].transitions[0]: closes the round 'a' -> 'b' -> 'c' -> 'a', each on time_in_phase_s: 0"));
  // What is not such a round: a pass-through phase, a restart after a time, a round that waits somewhere.
  for (const char* fine : {R"(name: m
phases:
  - {name: a, field: go_x, transitions: [{when: {time_in_phase_s: 0}, goto: b}]}
  - {name: b, field: go_x}
)",
                           R"(name: m
phases:
  - {name: a, field: go_x, transitions: [{when: {time_in_phase_s: 30}, goto: a}]}
)",
                           R"(name: m
phases:
  - {name: a, field: go_x, transitions: [{when: {time_in_phase_s: 0}, goto: b}]}
  - {name: b, field: go_x, transitions: [{when: {time_in_phase_s: 0.5}, goto: a}]}
)"}) {
    INFO(fine);
    CHECK(Parse(fine).ok());
  }
}

TEST_CASE("names longer than the wire carries are refused by the checks, not cut", "[mission][validate]") {
  MissionSpec m = Parse(kGood).value();
  m.phases[0].transitions[0].contact_id = std::string(40, 'z');
  m.phases[2].name = std::string(32, 'p');
  const std::string all = ToString(ValidateMission(m));
  CHECK_THAT(all, Catch::Contains("phases[0].transitions[0].when.contact_in_polygon.contact: longer than 31 characters"));
  CHECK_THAT(all, Catch::Contains("phases[2].name: longer than 31 characters"));
}

TEST_CASE("CompileMission keeps each phase's compiled tree, the same field as compiling it alone",
          "[mission][validate]") {
  const MissionSpec m = Parse(kGood).value();
  const Result<std::vector<field::Field>> fields = CompileMission(m);
  REQUIRE(fields.ok());
  REQUIRE(fields->size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    const field::Field alone = field::Compile(m.phases[i].field).value();
    CHECK(fields.value()[i].Evaluate({12.5, -3}).x() == alone.Evaluate({12.5, -3}).x());
  }
  MissionSpec broken = m;
  broken.phases[2].field.nodes[0].params = field::Gain{std::nan("")};
  CHECK_FALSE(CompileMission(broken).ok());
}

TEST_CASE("the boat's wire checks refuse what no file would produce", "[mission][validate]") {
  MissionSpec m = Parse(kGood).value();
  SECTION("a tree node whose child is not after it (a kind index no spec can hold is refused by the transport)") {
    m.phases[0].field.nodes[0].children[0] = 0;
    CHECK_FALSE(ValidateMission(m).empty());
  }
  SECTION("a binding aimed past the tree") {
    m.phases[1].bindings[0].node = 40;
    const Errors e = ValidateMission(m);
    REQUIRE_FALSE(e.empty());
    CHECK(e.front().where == "phases[1].bind.escape_deg");
  }
  SECTION("a non-finite radius") {
    m.phases[0].transitions[1].condition = ConditionKind::kWithinRadius;
    m.phases[0].transitions[1].radius_m = std::nan("");
    CHECK_FALSE(ValidateMission(m).empty());
  }
  SECTION("an invalid tree parameter") {
    m.phases[1].field.nodes[0].params = field::Scale{-1};
    CHECK_FALSE(ValidateMission(m).empty());
  }
}

}  // namespace
}  // namespace vfleet::mission
