// Faults in an in-process fleet (tests/support/in_process_fleet.hpp): a boat enters the
// failsafe its mission declares within the declared time when it loses the shore, its contacts
// or its own state, and leaves it when the input is back; a restarted boat resumes its phase; a
// restarted physics takes the run up exactly where it was; the hull's watchdog takes over a
// silent controller; a second process claiming a boat's id is refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/core/angles.hpp"
#include "common/mission/mission_yaml.hpp"
#include "tests/support/in_process_fleet.hpp"
#include "tests/support/probe.hpp"
#include "tests/support/sample_messages.hpp"

namespace vfleet::test {
namespace {

double SecondsSince(const InProcessFleet& fleet, Clock::TimePoint t) {
  return std::chrono::duration<double>(const_cast<InProcessFleet&>(fleet).clock().Now() - t).count();
}

TEST_CASE("a lost shore puts the boat in its declared failsafe phase within the declared time, and back",
          "[services][failsafe]") {
  InProcessFleet fleet(ServiceScenario("failsafe.yaml"));
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 100; }));
  REQUIRE(fleet.boat("m1").status().phase == "out");
  fleet.Kill("shore");
  const Clock::TimePoint killed = fleet.clock().Now();
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().failsafe == "lost_shore"; }));
  // 5 s after the last heartbeat, which came at most 1 s before the shore died.
  const double after = SecondsSince(fleet, killed);
  CHECK(after >= 4.0);
  CHECK(after <= 5.0 + 0.011);
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().phase == "hold"; }, std::chrono::seconds(1)));
  probe.Take();
  const msgs::Event* entered = probe.FirstEvent(msgs::EventKind::kFailsafeEntered, "m1", "lost_shore");
  REQUIRE(entered != nullptr);
  CHECK_THAT(entered->detail, Catch::Contains("no heartbeat from the shore"));
  CHECK_THAT(entered->detail, Catch::Contains("phase 'hold'"));
  // m2 declares nothing: the default reports a lost shore after 30 s and goes on with the mission.
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m2").status().failsafe == "lost_shore"; }));
  CHECK(SecondsSince(fleet, killed) >= 29.0);
  CHECK(fleet.boat("m2").status().phase == "run");
  CHECK(fleet.boat("m2").status().mode == msgs::BoatMode::kAuto);

  const std::uint64_t out_since = probe.FirstEvent(msgs::EventKind::kPhaseChange, "m1", "out")->stamp_ns;
  fleet.Restart("shore");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().failsafe.empty(); }));
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().phase == "out"; }, std::chrono::seconds(1)));
  // Back where it was: the phase "out" as it was entered, not entered again.
  CHECK(fleet.boat("m1").status().phase_since_ns == out_since);
  CHECK(fleet.boat("m1").active_revision() == 1);  // the restarted shore took the mission back
  probe.Take();
  CHECK(probe.FirstEvent(msgs::EventKind::kFailsafeExited, "m1", "lost_shore") != nullptr);
}

TEST_CASE("a mission pushed by a one-shot shore survives a restart of the boat, and one of the run's shore",
          "[services][faults]") {
  InProcessFleet fleet(ServiceScenario("solo.yaml"));
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == 1; }));
  {
    // `vfleet-shore push`: its own participant, gone once the boat has acknowledged.
    std::unique_ptr<transport::Bus> bus = fleet.Connect("push");
    shore::ShoreStation push(*bus, fleet.clock());
    Result<mission::MissionSpec> spec =
        mission::ParseMission(YAML::Load("{name: west, phases: [{name: w, field: {rotate: {deg: 180, of: go_x}}}]}"), "");
    REQUIRE(spec.ok());
    const shore::Sent sent = push.Push({msgs::Mission{"m1", 0, *spec, {}}});
    REQUIRE(sent.at("m1") == 2);
    REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == 2; }));
  }
  // The run's shore hears m1 acknowledge it (its status, once a second) and keeps it.
  const std::uint64_t pushed_at = fleet.physics().step();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= pushed_at + 30; }));
  fleet.Kill("boat-m1");
  fleet.Restart("boat-m1");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() > 0; }));
  CHECK(fleet.boat("m1").active_revision() == 2);
  CHECK(fleet.boat("m1").status().mission_name == "west");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().phase == "w"; }, std::chrono::seconds(5)));

  // A restarted shore leaves m1 to the mission pushed since, rather than the scenario's.
  fleet.Kill("shore");
  fleet.Restart("shore");
  const std::uint64_t restarted_at = fleet.physics().step();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= restarted_at + 30; }));
  CHECK(fleet.boat("m1").active_revision() == 2);
  CHECK(fleet.boat("m1").status().mission_name == "west");
}

TEST_CASE("stale contacts: carried on along their course until the failsafe halts the boat, and back when the lists are",
          "[services][failsafe]") {
  InProcessFleet fleet(ServiceScenario("failsafe.yaml"));
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 50; }));
  fleet.Kill("ais");
  // Physics steps on without the lists (2 s timeout each step); the contacts age in the boat's
  // time, 0.1 s a step. 5 steps on, the drifter is where its course and speed put it, not where
  // the last list had it.
  // The last list is of the step physics was at, or of the next (lists go out a step ahead).
  const std::uint64_t killed_at = fleet.physics().step();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= killed_at + 7; }));
  probe.Take();
  const msgs::BoatStatus& s = probe.status("m1");
  REQUIRE(s.nearest_contact == "drifter");
  const double t = static_cast<double>(s.stamp_ns) * 1e-9;
  const msgs::VehicleState* m1 = nullptr;
  for (const auto& f : probe.fleet_states()) {
    if (f.stamp_ns == s.stamp_ns) m1 = &f.states[0];
  }
  REQUIRE(m1 != nullptr);
  const Eigen::Vector2d drifter = Eigen::Vector2d(0, -60) + t * Eigen::Vector2d(1.0, 0.5);
  CHECK(s.nearest_contact_m == Approx((drifter - Eigen::Vector2d(m1->x_m, m1->y_m)).norm()).epsilon(1e-9));

  // 1 s of contacts' age (10 steps): m1 halts.
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().failsafe == "stale_contacts"; }));
  CHECK(fleet.physics().step() >= killed_at + 10);
  CHECK(fleet.physics().step() <= killed_at + 12);
  REQUIRE(fleet.RunUntil([&] {
    probe.Take();
    return probe.last_command("m1").step + 1 >= fleet.physics().step();
  }));
  CHECK_FALSE(probe.last_command("m1").motor_on);
  CHECK(fleet.boat("m1").status().mode == msgs::BoatMode::kStopped);

  fleet.Restart("ais");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().failsafe.empty(); }));
  REQUIRE(fleet.RunUntil([&] {
    probe.Take();
    return probe.last_command("m1").motor_on;
  }));
  CHECK(fleet.boat("m1").status().mode == msgs::BoatMode::kAuto);
}

TEST_CASE("a boat that loses its own state lets go of the helm within the declared time", "[services][failsafe]") {
  InProcessFleet fleet(ServiceScenario("failsafe.yaml"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 50; }));
  fleet.Kill("physics");
  const Clock::TimePoint killed = fleet.clock().Now();
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().failsafe == "stale_state"; }));
  CHECK(SecondsSince(fleet, killed) >= 2.0);
  CHECK(SecondsSince(fleet, killed) <= 2.0 + 0.011);
  // m2's default is 3 s.
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m2").status().failsafe == "stale_state"; }));
  CHECK(SecondsSince(fleet, killed) >= 3.0);
  fleet.Restart("physics");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().failsafe.empty() && fleet.physics().step() >= 80; }));
  CHECK(fleet.physics().stats().taken_up_at.has_value());
}

TEST_CASE("a restarted physics takes the run up where it was: the states are those of a run without the fault",
          "[services][faults]") {
  const auto run = [](bool fault) {
    InProcessFleet fleet(ServiceScenario("patrol.yaml"));
    Probe probe(fleet.Join("probe"));
    if (fault) {
      REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 300; }));
      fleet.Kill("physics");
      fleet.RunUntil([] { return false; }, std::chrono::seconds(1));
      fleet.Restart("physics");
    }
    REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 700; }));
    if (fault) CHECK(fleet.physics().stats().taken_up_at.value_or(0) >= 299);
    probe.Take();
    return probe.fleet_states();
  };
  const auto plain = run(false);
  const auto faulty = run(true);
  // Every step once (the step taken up at is published again by the new physics: the same one).
  std::map<std::uint64_t, const msgs::FleetState*> by_step;
  for (const auto& f : faulty) {
    auto [it, added] = by_step.emplace(f.step, &f);
    if (!added) CHECK(transport::test::Same(*it->second, f));
  }
  REQUIRE(by_step.size() >= 700);
  for (const auto& f : plain) {
    auto it = by_step.find(f.step);
    if (it == by_step.end()) continue;
    for (std::size_t i = 0; i < f.states.size(); ++i) {
      INFO("step " << f.step << " boat " << f.states[i].vehicle_id);
      REQUIRE(it->second->states[i].x_m == f.states[i].x_m);
      REQUIRE(it->second->states[i].heading_rad == f.states[i].heading_rad);
    }
  }
}

TEST_CASE("a restarted boat resumes the phase it was in, with what its bindings computed", "[services][faults]") {
  InProcessFleet fleet(ServiceScenario("patrol.yaml"));
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("s1").status().phase == "circle" && fleet.physics().step() >= 400; }));
  const std::uint64_t since = fleet.boat("s1").status().phase_since_ns;
  fleet.Kill("boat-s1");
  fleet.RunUntil([] { return false; }, std::chrono::milliseconds(500));
  fleet.Restart("boat-s1");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("s1").active_revision() == 1 && fleet.physics().step() >= 450; }));
  CHECK(fleet.boat("s1").status().phase == "circle");
  CHECK(fleet.boat("s1").status().phase_since_ns == since);
  probe.Take();
  int reach = 0;
  for (const auto& e : probe.events()) reach += e.kind == msgs::EventKind::kPhaseChange && e.subject == "s1" && e.other == "reach";
  CHECK(reach == 1);  // entered once, at the start: not again after the restart
}

TEST_CASE("a restarted boat sent home heads for its start, not for where it restarted", "[services][faults]") {
  InProcessFleet fleet(ServiceScenario("solo.yaml"));
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 150; }));  // well east of the start
  fleet.Kill("boat-m1");
  fleet.Restart("boat-m1");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == 1 && fleet.physics().step() >= 160; }));
  fleet.shore().Command("m1", msgs::FleetCommandKind::kReturnHome, "");
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").status().mode == msgs::BoatMode::kHome; }));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 260; }));
  probe.Take();
  const msgs::VehicleState& at = probe.state("m1");
  REQUIRE(std::hypot(at.x_m, at.y_m) > 5);
  const double to_start = std::atan2(-at.y_m, -at.x_m);  // the start: (0, 0)
  CHECK(std::abs(WrapPi(fleet.boat("m1").status().desired_heading_rad - to_start)) < 0.2);
}

TEST_CASE("the hull's watchdog stops a silent controller's motor, and hands it back when it answers",
          "[services][faults]") {
  InProcessFleet fleet(ServiceScenario("failsafe.yaml"));
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 100; }));
  fleet.Kill("boat-m2");
  const Clock::TimePoint killed = fleet.clock().Now();
  REQUIRE(fleet.RunUntil([&] {
    probe.Take();
    return probe.FirstEvent(msgs::EventKind::kWatchdog, "m2", "unattended") != nullptr;
  }));
  CHECK(SecondsSince(fleet, killed) >= 3.0);
  // Coasting from then on: m2's speed through the water falls.
  const std::uint64_t from = fleet.physics().step();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= from + 3; }));
  probe.Take();
  const auto& states = probe.fleet_states();
  REQUIRE(states.size() >= 3);
  CHECK(states.back().states[1].surge_mps < states[states.size() - 3].states[1].surge_mps);
  fleet.Restart("boat-m2");
  REQUIRE(fleet.RunUntil([&] {
    probe.Take();
    return probe.FirstEvent(msgs::EventKind::kWatchdog, "m2", "back") != nullptr;
  }));
}

TEST_CASE("in lock-step a boat the watchdog took over is not waited for, until it answers again",
          "[services][faults]") {
  scenario::Scenario s = scenario::LoadScenario(ServiceScenario("failsafe.yaml")).value();
  s.clock.mode = msgs::ClockMode::kLockStep;  // step_timeout_s 2, watchdog_s 3
  InProcessFleet fleet(std::move(s), InProcessFleet::Options{});
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 100; }));
  CHECK(fleet.physics().stats().late_steps == 0);
  fleet.Kill("boat-m2");
  REQUIRE(fleet.RunUntil([&] {
    probe.Take();
    return probe.FirstEvent(msgs::EventKind::kWatchdog, "m2", "unattended") != nullptr;
  }));
  // Two steps went on without m2's answer: the first when its wait ran out (2 s), the second
  // when the watchdog took m2 over (3 s of silence). The next 200 go by without a wait for it
  // (each would wait out step_timeout_s, 2 s of the manual clock, if it were still awaited).
  CHECK(fleet.physics().stats().late_steps == 2);
  const std::uint64_t from = fleet.physics().step();
  const Clock::TimePoint t0 = fleet.clock().Now();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= from + 200; }, std::chrono::seconds(2)));
  CHECK(SecondsSince(fleet, t0) < 2.0);
  CHECK(fleet.physics().stats().late_steps == 2);
  // Back: waited for again, so no step goes on without it.
  fleet.Restart("boat-m2");
  REQUIRE(fleet.RunUntil([&] {
    probe.Take();
    return probe.FirstEvent(msgs::EventKind::kWatchdog, "m2", "back") != nullptr;
  }));
  const std::uint64_t back = fleet.physics().step();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= back + 50; }));
  CHECK(fleet.physics().stats().late_steps == 2);
}

TEST_CASE("a second process claiming a boat's id is refused, and the first goes on", "[services][faults]") {
  InProcessFleet fleet(ServiceScenario("failsafe.yaml"));  // real time: the run outlasts the claim window
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 20 && fleet.boat("m1").status().id_claimed; }));
  boat::BoatConfig twin;
  twin.id = "m1";
  twin.instance = 1;  // lower than any drawn: only the claim held protects the first
  boat::BoatNode second(twin, fleet.Join("boat-m1-again"), fleet.clock());
  REQUIRE(fleet.RunUntil([&] {
    second.Spin(std::chrono::nanoseconds(0));
    return !second.refusal().empty();
  }, std::chrono::seconds(1)));
  CHECK_THAT(second.refusal(), Catch::Contains("boat id 'm1' is taken"));
  CHECK_FALSE(second.Spin(std::chrono::nanoseconds(0)));
  const std::uint64_t at = fleet.physics().step();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= at + 20; }));
  CHECK(fleet.boat("m1").active_revision() == 1);
  probe.Take();
  bool refused = false;  // the newcomer says so on the bus
  for (const auto& e : probe.events()) refused = refused || (e.subject == "m1" && e.other == "id-taken");
  CHECK(refused);
}

TEST_CASE("two processes new to one boat id: the lower instance holds it, the other refuses", "[services][faults]") {
  InProcessFleet fleet(ServiceScenario("patrol.yaml"));
  boat::BoatConfig a;
  a.id = "x9";
  a.instance = 7;
  boat::BoatConfig b = a;
  b.instance = 5;
  boat::BoatNode first(a, fleet.Join("boat-x9-a"), fleet.clock());
  boat::BoatNode second(b, fleet.Join("boat-x9-b"), fleet.clock());
  REQUIRE(fleet.RunUntil([&] {
    first.Spin(std::chrono::nanoseconds(0));
    second.Spin(std::chrono::nanoseconds(0));
    return !first.refusal().empty() || second.status().id_claimed;
  }, std::chrono::seconds(5)));
  CHECK_THAT(first.refusal(), Catch::Contains("instance 5"));
  REQUIRE(fleet.RunUntil([&] {
    second.Spin(std::chrono::nanoseconds(0));
    return second.status().id_claimed;
  }, std::chrono::seconds(5)));
  CHECK(second.refusal().empty());
}

}  // namespace
}  // namespace vfleet::test
