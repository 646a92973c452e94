// Scenario files: every shipped scenario loads; malformed ones are refused with the path.
#include <catch2/catch.hpp>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <vector>

#include "common/mission/mission_yaml.hpp"
#include "common/scenario/scenario.hpp"

namespace vfleet::scenario {
namespace {

std::string Write(const std::string& text) {
  char name[] = "/tmp/vfleet-scenario-XXXXXX.yaml";
  const int fd = mkstemps(name, 5);
  REQUIRE(fd >= 0);
  close(fd);
  std::ofstream(name) << text;
  return name;
}

// The .yaml files of a folder of the source tree, by path.
std::vector<std::string> YamlFiles(const std::string& folder) {
  const std::string dir = std::string(VFLEET_SOURCE_DIR) + "/" + folder;
  std::vector<std::string> files;
  DIR* d = opendir(dir.c_str());
  REQUIRE(d != nullptr);
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() >= 6 && name.substr(name.size() - 5) == ".yaml") files.push_back(dir + "/" + name);
  }
  closedir(d);
  return files;
}

TEST_CASE("every scenario in deploy/scenarios loads", "[scenario]") {
  const auto files = YamlFiles("deploy/scenarios");
  for (const auto& file : files) {
    INFO(file);
    const Result<Scenario> s = LoadScenario(file);
    if (!s) FAIL(ToString(s.errors()));
    for (const auto& b : s->boats) CHECK(b.mission.has_value());
  }
  CHECK(files.size() >= 1);
}

TEST_CASE("every mission in deploy/missions parses and passes the checks", "[scenario][mission]") {
  const auto files = YamlFiles("deploy/missions");
  for (const auto& file : files) {
    INFO(file);
    const auto m = mission::ParseMissionFile(file);
    if (!m) FAIL(ToString(m.errors()));
  }
  CHECK(files.size() >= 1);
}

TEST_CASE("obstacles move at constant velocity or along timed waypoints", "[scenario]") {
  ObstacleConfig line;
  line.start = {1, 2};
  line.velocity = {0.5, -1};
  CHECK((line.PositionAt(10) - Eigen::Vector2d(6, -8)).norm() < 1e-12);
  ObstacleConfig path;
  path.waypoints = {{0, {0, 0}}, {10, {10, 0}}, {20, {10, 10}}};
  CHECK((path.PositionAt(5) - Eigen::Vector2d(5, 0)).norm() < 1e-12);
  CHECK((path.PositionAt(15) - Eigen::Vector2d(10, 5)).norm() < 1e-12);
  CHECK((path.PositionAt(99) - Eigen::Vector2d(10, 10)).norm() < 1e-12);
  CHECK((path.VelocityAt(12) - Eigen::Vector2d(0, 1)).norm() < 1e-12);
}

TEST_CASE("malformed scenarios are refused with the path of each mistake", "[scenario][errors]") {
  const std::string path = Write(R"(
name: broken
clock: {mode: warp, period_s: 0}
boats:
  - {id: this-id-is-too-long, kind: submarine, start: {x: 0}}
  - {id: b, start: {x: 0, y: 0}, mission: {phases: [{name: a, field: wobble}]}}
  - {id: b, start: {x: 1, y: 1}}
  - {id: launch, start: {x: 2, y: 2}}
obstacles:
  - {id: z, radius_m: -1, waypoints: [{t_s: 0, x: 0, y: 0}]}
checks:
  - {phase_reached: {boat: nobody, phase: x}}
  - {teleport: {}}
colour: blue
)");
  const Result<Scenario> s = LoadScenario(path);
  std::remove(path.c_str());
  REQUIRE_FALSE(s.ok());
  const std::string all = ToString(s.errors());
  INFO(all);
  for (const char* fragment : {"clock.mode", "clock.period_s", "boats[0].id", "boats[0].kind", "boats[0].start.y",
                               "boats[1].mission.phases[0].field: unknown field 'wobble'",
                               "boats[2].id: duplicate id 'b', already boats[1].id (line 7)",
                               "boats[3].id: 'launch': 1 to 11 letters, digits, '_' or '-', and none of shore",
                               "obstacles[0].radius_m", "obstacles[0].waypoints", "unknown boat 'nobody'",
                               "unknown check 'teleport'", "unknown key 'colour'"}) {
    CHECK_THAT(all, Catch::Contains(fragment));
  }
}

TEST_CASE("numbers beyond what a scenario may ask for are refused with the key and the bound", "[scenario][errors]") {
  const std::string boat = "boats: [{id: m1, start: {x: 0, y: 0}}]\n";
  struct Bad {
    const char* yaml;
    const char* fragment;
  };
  // Each was run before as something nobody meant: a duration of 1e300 ran 0 s and passed, a
  // seed of -1 or a port of 3.5 were cut to another number, a current of 1e300 m/s moved the
  // boat 2e300 m in 2 s.
  for (const Bad& b : std::vector<Bad>{
           {"clock: {duration_s: 1e300}\n", "clock.duration_s: must be in ]0, 31622400] s, got 1e+300"},
           {"clock: {mode: scaled, speed: 1e-300}\n", "clock.speed: must be in [0.001, 1000], got 1e-300"},
           {"clock: {step_timeout_s: 1e300}\n", "clock.step_timeout_s: must be in ]0, 3600] s"},
           {"clock: {period_s: 1, duration_s: 0.5}\n",
            "clock.duration_s: is shorter than one control period (period_s 1 s), got 0.5"},
           {"wind: {seed: -1}\n", "wind.seed: must be a whole number in [0, 4294967295], got -1"},
           {"wind: {seed: 2.5}\n", "wind.seed: must be a whole number"},
           {"wind: {gust_mps: 1e300}\n", "wind.gust_mps: must be in [0, 40] m/s"},
           {"current: {x_mps: 30, y_mps: 40}\n", "current: speed 50 m/s is above 10 m/s"},
           {"ais: {udp_port: 3.5}\n", "ais.udp_port: must be a whole number in [0, 65535], got 3.5"},
           {"ais: {stale_after_s: -1}\n", "ais.stale_after_s: must be in ]0, 86400] s"},
           {"ais: {range_m: 0}\n", "ais.range_m: must be in ]0, 1000000] m, got 0"},
           {"ais: {range_m: .nan}\n", "ais.range_m: must be in ]0, 1000000] m"},
           {"ais: {files: ['']}\n", "ais.files[0]: expected a file name"},
           {"obstacles: [{id: z, radius_m: 1e300}]\n", "obstacles[0].radius_m: must be in ]0, 10000] m"},
           {"obstacles: [{id: z, start: [2e6, 0]}]\n", "obstacles[0].start: (2000000, 0) is more than 1000000 m"},
           {"obstacles: [{id: z, velocity: {x_mps: 0, y_mps: 150}}]\n",
            "obstacles[0].velocity: speed 150 m/s is above 100"},
           {"obstacles: [{id: z, waypoints: [{t_s: 0, x: 0, y: 0}, {t_s: 1e300, x: 0, y: 0}]}]\n",
            "obstacles[0].waypoints[1].t_s: must be in [-31622400, 31622400] s"},
       }) {
    const std::string path = Write(std::string(b.yaml) + boat);
    const Result<Scenario> s = LoadScenario(path);
    std::remove(path.c_str());
    INFO(b.yaml);
    REQUIRE_FALSE(s.ok());
    CHECK_THAT(ToString(s.errors()), Catch::Contains(b.fragment));
  }
  for (const char* bad_boat : {"boats: [{id: m1, start: {x: 0, y: -1e7}}]\n",
                               "boats: [{id: m1, start: {x: 0, y: 0}, mission: ''}]\n",
                               "boats: [{id: m1, start: {x: 0, y: 0}, start_delay_s: 1e300}]\n"}) {
    const std::string path = Write(bad_boat);
    const Result<Scenario> s = LoadScenario(path);
    std::remove(path.c_str());
    INFO(bad_boat);
    REQUIRE_FALSE(s.ok());
    CHECK_THAT(ToString(s.errors()), Catch::Contains("boats[0]."));
  }
  // The bounds themselves are accepted.
  const std::string path = Write("clock: {mode: scaled, speed: 1000, duration_s: 31622400, step_timeout_s: 3600}\n"
                                 "wind: {seed: 4294967295, speed_mps: 40, gust_mps: 40}\ncurrent: {x_mps: 6, y_mps: 8}\n"
                                 "ais: {udp_port: 65535, stale_after_s: 86400, range_m: 1000000}\n"
                                 "obstacles: [{id: z, radius_m: 10000, start: [1e6, -1e6], velocity: {x_mps: 60, y_mps: 80}}]\n"
                                 "boats: [{id: m1, start: {x: -1e6, y: 1e6}, start_delay_s: 31622400}]\n");
  const Result<Scenario> s = LoadScenario(path);
  std::remove(path.c_str());
  INFO((s ? std::string() : ToString(s.errors())));
  REQUIRE(s.ok());
  CHECK(s->wind.seed == 4294967295u);
  CHECK(s->ais.range_m == 1e6);
}

TEST_CASE("a file that is no YAML document is refused with where, and read no further than a bound", "[scenario][errors]") {
  struct Case {
    std::string text, expected;
  };
  // The first: Debian 12's yaml-cpp loops for ever (and fills the memory) in LoadAll on it.
  for (const Case& c : {Case{"  - name: x\n  , boats\n", "not valid YAML: line 2, column 3: unexpected ','"},
                        Case{"- name: x\n, boats\n", "not valid YAML: line 2, column 1: unexpected ','"},
                        Case{"name: x\n---\nname: y\n", "holds 2 YAML documents, expected one"},
                        Case{"", "empty: holds no YAML document"}, Case{"# nothing\n", "empty: holds no YAML document"},
                        Case{"name: [x\n", "not valid YAML: line 2"},
                        Case{"- a list\n", "expected a map of keys (line 1)"},
                        Case{std::string(1000, '['), "levels deep, deeper than the YAML reader goes"}}) {
    const std::string path = Write(c.text);
    const Result<Scenario> s = LoadScenario(path);
    std::remove(path.c_str());
    INFO(c.text);
    REQUIRE_FALSE(s.ok());
    CHECK_THAT(ToString(s.errors()), Catch::StartsWith(path + ": ") && Catch::Contains(c.expected) &&
                                         !Catch::Contains(": : "));
  }
  // A mission file says the same of itself.
  const std::string list = Write("- a list\n");
  const auto mission = mission::ParseMissionFile(list);
  std::remove(list.c_str());
  REQUIRE_FALSE(mission.ok());
  CHECK(ToString(mission.errors()) == list + ": expected a map of keys (line 1)");
  const Result<Scenario> zero = LoadScenario("/dev/zero");
  REQUIRE_FALSE(zero.ok());
  CHECK(ToString(zero.errors()) == "/dev/zero: is larger than 64 MiB: not a configuration file");
  const Result<Scenario> folder = LoadScenario("/tmp");
  REQUIRE_FALSE(folder.ok());
  CHECK(ToString(folder.errors()) == "/tmp: is a folder, not a file");
  const Result<Scenario> missing = LoadScenario("/nonexistent/s.yaml");
  REQUIRE_FALSE(missing.ok());
  CHECK(ToString(missing.errors()) == "/nonexistent/s.yaml: cannot open file: No such file or directory");
}

TEST_CASE("checks that could mean nothing are refused: no distance, a window backwards, a flat area, a phase "
          "the mission has not", "[scenario][errors]") {
  const std::string path = Write(R"(
boats:
  - {id: m1, start: {x: 0, y: 0}, mission: {name: east, phases: [{name: go, field: go_x}, {name: home, field: go_x}]}}
  - {id: m2, start: {x: 9, y: 0}}
checks:
  - min_separation: {min_m: -1}
  - inside_area: {boat: m1, polygon: [[0, 0], [10, 0], [10, 10]], from_s: 100, to_s: 10}
  - outside_area: {boat: m1, polygon: [[0, 0], [5, 5], [10, 10]]}
  - phase_reached: {boat: m1, phase: hoem}
  - phase_reached: {boat: m1, phase: go, before_s: -3}
  - inside_area: {boat: m1, polygon: [[0, 0], [10, 0], [10, 10]], until_phase: gone}
  - radial_error: {boat: m1, radius_m: 0, max_m: -2}
  - phase_reached: {boat: m2, phase: anything}
  - inside_area: {boat: m1, polygon: [[0, 0], [10, 10], [10, 0], [0, 10]]}
  - min_separation: {min_m: 5, boat: m1, other: m1}
  - min_separation: {min_m: 5, other: nosuch}
  - min_separation: {min_m: 5, boat: m1, other: m2}
)");
  const Result<Scenario> s = LoadScenario(path);
  std::remove(path.c_str());
  REQUIRE_FALSE(s.ok());
  const std::string all = ToString(s.errors());
  INFO(all);
  for (const char* fragment :
       {"checks[0].min_separation.min_m: must be in ]0, 1000000] m, got -1",
        "checks[1].inside_area.to_s: must not be before from_s (100 s), got 10",
        "checks[2].outside_area.polygon: encloses no area: its vertices are on one line",
        "checks[3]: 'm1 reaches phase 'hoem'' names phase 'hoem', which m1's mission 'east' does not have (its "
        "phases: go, home)",
        "checks[4].phase_reached.before_s: must be in [0, ", "checks[5]: 'm1 inside the area' names phase 'gone'",
        "checks[6].radial_error.radius_m: must be in ]0, 1000000] m, got 0",
        "checks[6].radial_error.max_m: must be in [0, 1000000] m, got -2",
        "checks[8].inside_area.polygon: its edges cross: [0] (0, 0) to [1] (10, 10) and [2] (10, 0) to [3] (0, 10)",
        "checks[9].min_separation.other: names the boat itself ('m1')",
        "checks[10].min_separation.other: names 'nosuch', which is no boat or obstacle of the scenario"}) {
    CHECK_THAT(all, Catch::Contains(fragment));
  }
  // m2 has no mission here (the shore may give it one): its phase is not known yet.
  CHECK_THAT(all, !Catch::Contains("checks[7]"));
  CHECK_THAT(all, !Catch::Contains("checks[11]"));  // two boats of the scenario
}

TEST_CASE("a separation from a vessel the scenario does not name is taken when an AIS feed may report it",
          "[scenario]") {
  const std::string path = Write(R"(
ais: {udp_port: 40123}
boats:
  - {id: m1, start: {x: 0, y: 0}}
checks:
  - min_separation: {min_m: 5, boat: m1, other: "244670000"}
)");
  const Result<Scenario> s = LoadScenario(path);
  std::remove(path.c_str());
  CHECK(s.ok());
}

TEST_CASE("a number is a decimal written out: not a string, not hex, not beyond a double's range", "[scenario][errors]") {
  struct Bad {
    const char* value;
    const char* said;
  };
  for (const Bad& b : {Bad{"!!str 30", "got '30'"}, Bad{"!foo 30", "got '30'"}, Bad{"\"30\"", "got '30'"},
                       Bad{"0x10", "got '0x10'"}, Bad{"0x1p3", "got '0x1p3'"}, Bad{"inf", "got 'inf'"},
                       Bad{"1e-400", "got '1e-400' (too small for a double (it would be 0))"},
                       Bad{"1e400", "got '1e400' (too large for a double)"}, Bad{"1.2.3", "got '1.2.3'"}}) {
    const std::string path = Write(std::string("boats: [{id: m1, start: {x: ") + b.value + ", y: 0}}]\n" +
                                   "obstacles: [{id: r, radius_m: " + b.value + "}]\n");
    const Result<Scenario> s = LoadScenario(path);
    std::remove(path.c_str());
    INFO(b.value);
    REQUIRE_FALSE(s.ok());
    CHECK_THAT(ToString(s.errors()), Catch::Contains("obstacles[0].radius_m: expected a finite number, " +
                                                     std::string(b.said)));
  }
  // YAML's own spellings of a number still are one.
  const std::string path = Write("boats: [{id: m1, start: {x: !!float 3, y: -0.5e1}}]\nobstacles: [{id: r, radius_m: +.5}]\n");
  const Result<Scenario> s = LoadScenario(path);
  std::remove(path.c_str());
  REQUIRE(s.ok());
  CHECK(s->boats[0].start.x() == 3.0);
  CHECK(s->boats[0].start.y() == -5.0);
  CHECK(s->obstacles[0].radius_m == 0.5);
}

TEST_CASE("a named pipe no one writes to is an empty file, not a wait for ever", "[scenario][errors]") {
  char dir[] = "/tmp/vfleet-fifo-XXXXXX";
  REQUIRE(mkdtemp(dir) != nullptr);
  const std::string fifo = std::string(dir) + "/scenario.yaml";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const Result<Scenario> s = LoadScenario(fifo);
  std::remove(fifo.c_str());
  rmdir(dir);
  REQUIRE_FALSE(s.ok());
  CHECK(ToString(s.errors()) == fifo + ": empty: holds no YAML document");
}

TEST_CASE("a command line's --duration must hold one control period at least", "[scenario][errors]") {
  ClockConfig clock;
  clock.period_s = 0.5;
  CHECK(CheckDuration(clock, 0.5).ok());
  const auto short_run = CheckDuration(clock, 0.2);
  REQUIRE_FALSE(short_run.ok());
  CHECK(ToString(short_run.errors()) == "--duration: is shorter than one control period (0.5 s), got 0.2");
}

TEST_CASE("a boat shares its intent unless the scenario says share_intent: false", "[scenario]") {
  const std::string path = Write(R"(
name: intents
boats:
  - {id: a, start: {x: 0, y: 0}}
  - {id: b, start: {x: 10, y: 0}, share_intent: false}
)");
  const Result<Scenario> s = LoadScenario(path);
  std::remove(path.c_str());
  REQUIRE(s.ok());
  CHECK(s->boats[0].share_intent);
  CHECK_FALSE(s->boats[1].share_intent);
  const std::string bad = Write("name: bad\nboats:\n  - {id: a, start: {x: 0, y: 0}, share_intent: sometimes}\n");
  const Result<Scenario> refused = LoadScenario(bad);
  std::remove(bad.c_str());
  REQUIRE_FALSE(refused.ok());
  CHECK_THAT(ToString(refused.errors()), Catch::Contains("boats[0].share_intent"));
}

TEST_CASE("vessels whose hulls overlap at the start are named, with how far apart they are", "[scenario]") {
  const std::string path = Write(R"(
boats:
  - {id: m1, start: {x: 0, y: 0}}
  - {id: m2, start: {x: 1.5, y: 0}}
  - {id: m3, start: {x: 50, y: 0}}
obstacles:
  - {id: rock, radius_m: 1, start: [0, 1.5]}
  - {id: ferry, radius_m: 4, waypoints: [{t_s: 0, x: 52, y: 0}, {t_s: 10, x: 100, y: 0}]}
  - {id: far, radius_m: 1, start: [0, 30]}
)");
  const Result<Scenario> s = LoadScenario(path);
  std::remove(path.c_str());
  REQUIRE(s.ok());
  std::vector<std::string> said;
  for (const auto& o : StartOverlaps(*s)) said.push_back(StartOverlapText(o));
  CHECK(said == std::vector<std::string>{
                    "m1 and m2 overlap at the start (1.5 m apart, under 2 m): the run begins with a collision",
                    "m1 and rock overlap at the start (1.5 m apart, under 2 m): the run begins with a collision",
                    "m3 and ferry overlap at the start (2 m apart, under 5 m): the run begins with a collision"});
}

TEST_CASE("a fleet larger than one fleet state carries is refused, the largest is accepted", "[scenario][errors]") {
  auto fleet = [](std::size_t n) {
    std::string text = "name: big\nclock: {mode: lockstep, period_s: 0.1, duration_s: 1}\nboats:\n";
    for (std::size_t i = 0; i < n; ++i) {
      text += "  - {id: b" + std::to_string(i) + ", kind: motorboat, start: {x: " + std::to_string(10.0 * i) + ", y: 0}}\n";
    }
    return text;
  };
  const std::string largest = Write(fleet(msgs::kMaxFleet));
  const Result<Scenario> ok = LoadScenario(largest);
  std::remove(largest.c_str());
  CHECK(ok.ok());
  const std::string over = Write(fleet(msgs::kMaxFleet + 1));
  const Result<Scenario> refused = LoadScenario(over);
  std::remove(over.c_str());
  REQUIRE_FALSE(refused.ok());
  CHECK_THAT(ToString(refused.errors()), Catch::Contains("boats: " + std::to_string(msgs::kMaxFleet + 1) + " boats"));
}

}  // namespace
TEST_CASE("a command line's clock replaces the scenario's, and a malformed one is refused", "[scenario]") {
  ClockConfig c;
  REQUIRE(OverrideClock(c, "scaled:2.5"));
  CHECK(c.mode == msgs::ClockMode::kScaled);
  CHECK(c.speed == 2.5);
  REQUIRE(OverrideClock(c, "realtime"));
  CHECK(c.mode == msgs::ClockMode::kRealTime);
  CHECK(c.speed == 1);
  REQUIRE(OverrideClock(c, "lockstep"));
  CHECK(c.mode == msgs::ClockMode::kLockStep);
  for (const char* bad :
       {"", "scaled", "scaled:", "scaled:0", "scaled:-1", "scaled:2x", "scaled:5000", "scaled:1e-300", "fast"}) {
    ClockConfig before;
    before.speed = 3;
    ClockConfig d = before;
    auto r = OverrideClock(d, bad);
    REQUIRE_FALSE(r);
    CHECK(r.errors().front().where == "--clock");
    CHECK(d.speed == 3);  // left as it was
  }
}

}  // namespace vfleet::scenario
