// vfleet-boat's logic (services/boat/boat_node.hpp) in an in-process fleet: a mission pushed and
// acknowledged, a mission refused while the last good one keeps running, phase changes on the
// mission's conditions, fleet commands, the motor stop of a mission's phase.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/core/angles.hpp"
#include "common/mission/mission_yaml.hpp"
#include "common/transport/memory/memory_bus.hpp"
#include "tests/support/in_process_fleet.hpp"
#include "tests/support/probe.hpp"

namespace vfleet::test {
namespace {

msgs::Mission MissionFromText(const std::string& id, const std::string& text,
                              mission::Checks checks = mission::Checks::kChecked) {
  Result<mission::MissionSpec> spec = mission::ParseMission(YAML::Load(text), "", checks);
  if (!spec) FAIL(ToString(spec.errors()));
  return msgs::Mission{id, 0, *spec, {}};
}

// Boat m1 alone on an in-process bus, its inputs written by hand as physics would write them.
struct HandFedBoat {
  explicit HandFedBoat(boat::BoatConfig c) : config(std::move(c)), boat(config, *boat_bus, clock) {}
  // Spins the boat a few times: whether it answered with a command meanwhile.
  bool Answered() {
    for (int i = 0; i < 5; ++i) boat.Spin(std::chrono::nanoseconds(0));
    return !commands_in->Take().empty();
  }
  transport::memory::MemoryDomain domain;
  ManualClock clock;
  std::unique_ptr<transport::Bus> boat_bus = domain.Join("boat-m1");
  std::unique_ptr<transport::Bus> physics_bus = domain.Join("physics");
  boat::BoatConfig config;
  boat::BoatNode boat;
  std::unique_ptr<transport::Writer<msgs::FleetState>> fleet_out =
      transport::MakeWriter(*physics_bus, transport::kFleetStateTopic);
  std::unique_ptr<transport::Reader<msgs::ActuatorCommand>> commands_in =
      transport::MakeReader(*physics_bus, transport::CommandTopicOf(config.id));
};

boat::BoatConfig BoatM1(double contact_range_m = 0) {
  boat::BoatConfig config;
  config.id = "m1";
  config.contacts.range_m = contact_range_m;
  return config;
}

TEST_CASE("a pushed mission is acknowledged on the boat's status and as an event", "[services][boat]") {
  InProcessFleet fleet(ServiceScenario("patrol.yaml"));
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == 1 && fleet.boat("s1").active_revision() == 1; }));
  fleet.Round();
  probe.Take();
  CHECK(probe.status("m1").mission_revision == 1);
  CHECK(probe.status("m1").mission_name == "east-then-loiter");
  CHECK(probe.status("m1").mode == msgs::BoatMode::kAuto);
  CHECK(probe.Count(msgs::EventKind::kMissionAccepted, "m1") == 1);
  CHECK(fleet.shore().Unanswered({{"m1", 1}, {"s1", 1}}).empty());
}

TEST_CASE("a mission the boat's checks refuse is reported, and the last good one keeps running",
          "[services][boat]") {
  InProcessFleet fleet(ServiceScenario("patrol.yaml"));
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == 1; }));
  // Parsed without the checks, as `vfleet-shore push --unchecked` sends it.
  const shore::Sent sent = fleet.shore().Push({MissionFromText(
      "m1", "{name: astray, phases: [{name: a, field: go_x, transitions: [{when: {time_in_phase_s: 5}, goto: nowhere}]}]}",
      mission::Checks::kStructureOnly)});
  REQUIRE(sent.at("m1") == 2);
  REQUIRE(fleet.RunUntil([&] { return fleet.shore().Unanswered(sent).empty(); }));
  probe.Take();
  const msgs::BoatStatus& s = probe.status("m1");
  CHECK(s.rejected_revision == 2);
  CHECK_THAT(s.rejection, Catch::Contains("phases[0].transitions[0].goto: unknown phase 'nowhere'"));
  CHECK(s.mission_revision == 1);
  CHECK(s.mission_name == "east-then-loiter");
  CHECK(fleet.boat("m1").active_revision() == 1);
  CHECK(probe.Count(msgs::EventKind::kMissionRejected, "m1") == 1);
  // The next push is numbered above the refused revision and taken.
  const shore::Sent next = fleet.shore().Push({MissionFromText("m1", "{name: west, phases: [{name: w, field: {rotate: {deg: 180, of: go_x}}}]}")});
  CHECK(next.at("m1") == 3);
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == 3; }));
}

TEST_CASE("a tree no file would produce is refused on receipt, naming the node", "[services][boat]") {
  InProcessFleet fleet(ServiceScenario("solo.yaml"));
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == 1; }));
  mission::MissionSpec spec;
  spec.name = "bad-tree";
  // scale with k = -1: the YAML reader refuses it, a writer on the wire need not.
  spec.phases.push_back({"p", field::FieldSpec{{{field::Scale{-1}, {1}}, {field::GoX{}, {}}}}, {}, {}, false});
  const shore::Sent sent = fleet.shore().Push({msgs::Mission{"m1", 0, spec, {}}});
  REQUIRE(fleet.RunUntil([&] { return fleet.shore().Unanswered(sent).empty(); }));
  const msgs::BoatStatus& s = fleet.boat("m1").status();
  CHECK(s.rejected_revision == sent.at("m1"));
  CHECK_THAT(s.rejection, Catch::Contains("phases[0].field.scale.k: must be finite and > 0, got -1"));
  CHECK(fleet.boat("m1").active_revision() == 1);
}

TEST_CASE("the boat changes phase when a transition's condition holds, and says so", "[services][boat]") {
  InProcessFleet fleet(ServiceScenario("patrol.yaml"));
  Probe probe(fleet.Join("probe"));
  // s1 reaches for 30 s of simulated time, then circles; m1 loiters once within 10 m of (40, 0).
  REQUIRE(fleet.RunUntil([&] {
    probe.Take();
    return probe.Entered("s1", "circle") && probe.Entered("m1", "loiter");
  }));
  const msgs::Event* circle = probe.FirstEvent(msgs::EventKind::kPhaseChange, "s1", "circle");
  REQUIRE(circle != nullptr);
  CHECK(static_cast<double>(circle->stamp_ns) * 1e-9 == Approx(30.0).margin(0.11));
  const msgs::Event* loiter = probe.FirstEvent(msgs::EventKind::kPhaseChange, "m1", "loiter");
  REQUIRE(loiter != nullptr);
  CHECK(std::hypot(loiter->x_m - 40, loiter->y_m) <= 10.0);
  fleet.Round();
  probe.Take();
  CHECK(probe.status("s1").phase == "circle");
}

TEST_CASE("fleet commands stop, resume and send a boat home", "[services][boat]") {
  InProcessFleet fleet(ServiceScenario("solo.yaml"));
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 50; }));
  fleet.shore().Command("m1", msgs::FleetCommandKind::kStop, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().mode == msgs::BoatMode::kStopped; }));
  probe.Take();
  REQUIRE(fleet.RunUntil([&] {
    probe.Take();
    return probe.last_command("m1").step > fleet.physics().step() - 2 && !probe.last_command("m1").motor_on;
  }));
  CHECK(probe.last_command("m1").thrust_n == 0);

  fleet.shore().Command("*", msgs::FleetCommandKind::kResume, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().mode == msgs::BoatMode::kAuto; }));

  // Home: the start, (0, 0). By now the boat runs east, away from it.
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 150; }));
  fleet.shore().Command("m1", msgs::FleetCommandKind::kReturnHome, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().mode == msgs::BoatMode::kHome; }));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 250; }));
  probe.Take();
  const msgs::VehicleState& at = probe.state("m1");
  // Heading for home: the desired heading points at the start.
  const double to_home = std::atan2(-at.y_m, -at.x_m);
  CHECK(std::abs(WrapPi(fleet.boat("m1").status().desired_heading_rad - to_home)) < 0.2);
}

TEST_CASE("a pushed mission changes what a boat does, not whether: stopped stays stopped, aborted stays aborted",
          "[services][boat]") {
  InProcessFleet fleet(ServiceScenario("solo.yaml"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 20; }));
  const auto west = [] { return MissionFromText("m1", "{name: west, phases: [{name: w, field: {rotate: {deg: 180, of: go_x}}}]}"); };
  fleet.shore().Command("m1", msgs::FleetCommandKind::kStop, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().mode == msgs::BoatMode::kStopped; }));
  const shore::Sent sent = fleet.shore().Push({west()});
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == sent.at("m1"); }));
  fleet.Round();
  CHECK(fleet.boat("m1").status().mode == msgs::BoatMode::kStopped);
  CHECK(fleet.boat("m1").status().mission_name == "west");
  // Resumed, it runs the new mission.
  fleet.shore().Command("m1", msgs::FleetCommandKind::kResume, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().mode == msgs::BoatMode::kAuto; }));
  CHECK(fleet.boat("m1").status().phase == "w");

  fleet.shore().Command("m1", msgs::FleetCommandKind::kAbort, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().mode == msgs::BoatMode::kAborted; }));
  const shore::Sent again = fleet.shore().Push({west()});
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == again.at("m1"); }));
  const std::uint64_t at = fleet.physics().step();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= at + 20; }));
  CHECK(fleet.boat("m1").status().mode == msgs::BoatMode::kAborted);
}

TEST_CASE("an operator command sent while the boat is stopped waits for the mission to run again", "[services][boat]") {
  InProcessFleet fleet(ServiceScenario("solo.yaml"));
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == 1; }));
  const shore::Sent sent = fleet.shore().Push({MissionFromText(
      "m1", "{name: on-cue, phases: [{name: a, field: go_x, transitions: [{when: {operator: go}, goto: b}]}, "
            "{name: b, field: {rotate: {deg: 90, of: go_x}}}]}")});
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().phase == "a"; }));
  fleet.shore().Command("m1", msgs::FleetCommandKind::kStop, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().mode == msgs::BoatMode::kStopped; }));
  const std::uint64_t go = fleet.shore().Command("m1", msgs::FleetCommandKind::kOperator, "go");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().command_sequence == go; }));
  const std::uint64_t at = fleet.physics().step();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= at + 20; }));
  CHECK(fleet.boat("m1").status().phase == "a");  // stopped: the mission does not run
  fleet.shore().Command("m1", msgs::FleetCommandKind::kResume, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().phase == "b"; }, std::chrono::seconds(5)));
}

TEST_CASE("a sailboat sent home to windward beats up to it", "[services][boat]") {
  InProcessFleet fleet(ServiceScenario("upwind_home.yaml"));
  Probe probe(fleet.Join("probe"));
  // Downwind first: 40 m west of home, which is now dead upwind.
  REQUIRE(fleet.RunUntil([&] {
    probe.Take();
    return !probe.fleet_states().empty() && probe.state("s1").x_m < -40;
  }));
  fleet.shore().Command("s1", msgs::FleetCommandKind::kReturnHome, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("s1").status().mode == msgs::BoatMode::kHome; }));
  // Tacking up the 40 m (a 300 s budget; it takes about a third of it).
  const bool home = fleet.RunUntil([&] {
    probe.Take();
    return std::hypot(probe.state("s1").x_m, probe.state("s1").y_m) < 10 || fleet.physics().finished();
  });
  REQUIRE(home);
  probe.Take();
  CHECK(std::hypot(probe.state("s1").x_m, probe.state("s1").y_m) < 10);
}

TEST_CASE("a boat acknowledges each fleet command in its status and applies a resent one once", "[services][boat]") {
  InProcessFleet fleet(ServiceScenario("solo.yaml"));
  auto commands_out = transport::MakeWriter(fleet.Join("second-shore"), transport::kFleetCommandTopic);
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 20; }));
  const std::uint64_t stop = fleet.shore().Command("m1", msgs::FleetCommandKind::kStop, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().command_sequence == stop; }));
  CHECK(fleet.boat("m1").status().mode == msgs::BoatMode::kStopped);
  const std::uint64_t resume = fleet.shore().Command("m1", msgs::FleetCommandKind::kResume, "");
  CHECK(resume != stop);
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().command_sequence == resume; }));
  CHECK(fleet.boat("m1").status().mode == msgs::BoatMode::kAuto);

  // The stop again under its old sequence, as a shore resending it would: acknowledged, not applied.
  REQUIRE(commands_out->Write(msgs::FleetCommand{"m1", stop, msgs::FleetCommandKind::kStop, ""}));
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().command_sequence == stop; }));
  fleet.Round();
  CHECK(fleet.boat("m1").status().mode == msgs::BoatMode::kAuto);
  // A new sequence acts.
  REQUIRE(commands_out->Write(msgs::FleetCommand{"m1", stop + 100, msgs::FleetCommandKind::kStop, ""}));
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().mode == msgs::BoatMode::kStopped; }));
  CHECK(fleet.boat("m1").status().command_sequence == stop + 100);
}

TEST_CASE("a phase with stop_motor stops the motor and reports the boat stopped", "[services][boat]") {
  InProcessFleet fleet(ServiceScenario("solo.yaml"));
  Probe probe(fleet.Join("probe"));
  // 20 s of "run", then "stop".
  REQUIRE(fleet.RunUntil([&] {
    probe.Take();
    return probe.Entered("m1", "stop");
  }));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 230; }));
  probe.Take();
  CHECK_FALSE(probe.last_command("m1").motor_on);
  // It tells the others it means to stop, not where it still drifts.
  CHECK(probe.last_command("m1").has_intent);
  CHECK(probe.last_command("m1").intent_vx_mps == 0);
  CHECK(probe.last_command("m1").intent_vy_mps == 0);
  CHECK(fleet.boat("m1").status().mode == msgs::BoatMode::kStopped);
  CHECK(fleet.boat("m1").status().phase == "stop");
}

// Samples of different writers come in any order: a state that physics published after a wind
// measurement and a contact list is answered with those, even if they arrive after it.
TEST_CASE("a boat answers a state only with the wind and the contact lists physics had when it published it",
          "[services][boat]") {
  HandFedBoat fed(BoatM1());
  auto& fleet_out = fed.fleet_out;
  auto wind_out = transport::MakeWriter(*fed.physics_bus, transport::kWindTopic);
  auto contacts_out = transport::MakeWriter(*fed.physics_bus, transport::kContactListTopic);
  const auto answered = [&] { return fed.Answered(); };

  msgs::FleetState state;
  const auto at_step = [&](std::uint64_t step) {
    state.step = step;
    state.stamp_ns = step * 100'000'000ULL;
    msgs::VehicleState m1;
    m1.vehicle_id = "m1";
    m1.step = state.step;
    m1.stamp_ns = state.stamp_ns;
    state.states = {m1};
  };
  at_step(0);
  state.has_wind = true;
  state.wind_stamp_ns = 0;
  state.contact_sources = {{"ais", 1}};
  REQUIRE(fleet_out->Write(state));
  CHECK_FALSE(answered());  // neither the wind nor ais's list yet
  msgs::Wind wind;
  wind.from_rad = 1.0;
  wind.speed_mps = 3;
  REQUIRE(wind_out->Write(wind));
  CHECK_FALSE(answered());  // ais's list still missing
  msgs::ContactList list;
  list.source_id = "ais";
  list.step = 0;
  REQUIRE(contacts_out->Write(list));
  CHECK(answered());

  // A newer measurement named by the next state is waited for; an older one does not do.
  at_step(1);
  state.wind_stamp_ns = 100'000'000;
  list.step = 1;
  REQUIRE(contacts_out->Write(list));
  REQUIRE(fleet_out->Write(state));
  CHECK_FALSE(answered());
  wind.stamp_ns = 100'000'000;
  REQUIRE(wind_out->Write(wind));
  CHECK(answered());

  // Past the step wait, the boat answers with what it has (and says so once).
  at_step(2);
  state.contact_sources = {{"never-heard", 2}};
  REQUIRE(fleet_out->Write(state));
  CHECK_FALSE(answered());
  fed.clock.Advance(fed.config.wait_for_step);
  CHECK(answered());
}

// A contact list cut for another boat, in this boat's partition or in the default one, is a fault
// or a forgery: it must not stand in for the boat's own list of the step.
TEST_CASE("a boat does not take another boat's contact list for its own", "[services][boat]") {
  for (const double range_m : {0.0, 300.0}) {
    CAPTURE(range_m);
    HandFedBoat fed(BoatM1(range_m));
    auto& fleet_out = fed.fleet_out;
    auto contacts_out = transport::MakeWriter(*fed.physics_bus, range_m > 0 ? transport::BoatContactsTopicOf("m1")
                                                                           : transport::kContactListTopic);
    const auto answered = [&] { return fed.Answered(); };
    msgs::FleetState state;
    msgs::VehicleState m1;
    m1.vehicle_id = "m1";
    state.states = {m1};
    state.contact_sources = {{"ais", 1}};
    REQUIRE(fleet_out->Write(state));
    msgs::ContactList list;
    list.source_id = "ais";
    list.step = 0;
    list.range_m = range_m;
    list.recipient_id = "m2";
    REQUIRE(contacts_out->Write(list));
    CHECK_FALSE(answered());
    list.recipient_id = range_m > 0 ? "m1" : "";
    REQUIRE(contacts_out->Write(list));
    CHECK(answered());
  }
}

}  // namespace
}  // namespace vfleet::test
