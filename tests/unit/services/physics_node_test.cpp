// vfleet-physics' logic (services/physics/physics_node.hpp) in an in-process fleet: the
// lock-step protocol (a step integrates only once every boat that is up has answered it), a
// dead boat slowing the run by step_timeout_s per step without stopping it, a restarted physics
// taking the run up where the boats are, collisions as events, and runs that repeat exactly.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "common/scenario/scenario.hpp"
#include "common/transport/topics.hpp"
#include "tests/support/in_process_fleet.hpp"
#include "tests/support/probe.hpp"

namespace vfleet::test {
namespace {

TEST_CASE("lock-step: every step's states come once, in order, and the run ends on time", "[services][physics]") {
  InProcessFleet fleet(ServiceScenario("pair.yaml"));
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunToEnd());
  probe.Take();
  const auto& fleets = probe.fleet_states();
  // 30 s at 10 Hz: steps 0..300.
  REQUIRE(fleets.size() == 301);
  for (std::size_t k = 0; k < fleets.size(); ++k) {
    REQUIRE(fleets[k].step == k);
    REQUIRE(fleets[k].states.size() == 2);
  }
  const physics::RunStats stats = fleet.physics().stats();
  CHECK(stats.steps == 301);
  CHECK(stats.late_steps == 0);
  // go_x at 1.2 m/s cruise: both boats went about 30 m east in 30 s, on their own lines.
  const msgs::VehicleState& m1 = fleets.back().states[0];
  CHECK(m1.vehicle_id == "m1");
  CHECK(m1.x_m > 25);
  CHECK(std::abs(m1.y_m) < 1);
}

TEST_CASE("lock-step: physics integrates a step only with every answer of that step", "[services][physics]") {
  InProcessFleet fleet(ServiceScenario("pair.yaml"));
  Probe probe(fleet.Join("probe"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 40; }));
  probe.Take();
  // Each boat's command of step k was the one applied: its step number matches, for every k.
  for (const auto& f : probe.fleet_states()) CHECK(f.stamp_ns == f.step * 100'000'000ULL);
  CHECK(probe.last_command("m1").step + 1 >= fleet.physics().step());
  CHECK(fleet.physics().stats().late_steps == 0);
}

TEST_CASE("a boat that dies slows the run down by its watchdog period, not a step timeout at every step",
          "[services][physics]") {
  InProcessFleet fleet(ServiceScenario("pair.yaml"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 20; }));
  fleet.Kill("boat-m2");
  const Clock::TimePoint killed = fleet.clock().Now();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 60; }));
  // The step m2 died in waited step_timeout_s (2 s) of clock time, the next one until the
  // watchdog took m2's hull over (3 s of silence); the 38 after them did not wait for it.
  const double waited = std::chrono::duration<double>(fleet.clock().Now() - killed).count();
  CHECK(waited >= 3.0);
  CHECK(waited < 3.5);
  CHECK(fleet.physics().stats().late_steps == 2);
}

TEST_CASE("a broadcaster never heard of is waited for once, not at every step", "[services][physics]") {
  InProcessFleet fleet(ServiceScenario("patrol.yaml"));  // lock-step, one obstacle: physics expects contacts
  REQUIRE(fleet.has_broadcaster());
  fleet.Kill("ais");  // before its first list
  // Physics starts without it (after its start timeout), and step 0 waits out step_timeout_s for
  // the first list; no step after it waits.
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 1; }));
  CHECK(fleet.physics().stats().late_steps == 1);
  const Clock::TimePoint t1 = fleet.clock().Now();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 50; }));
  CHECK(std::chrono::duration<double>(fleet.clock().Now() - t1).count() < 1.0);
  CHECK(fleet.physics().stats().late_steps == 1);
  // Heard again: waited for again, at every step.
  fleet.Restart("ais");
  const std::uint64_t restarted = fleet.physics().step();
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= restarted + 30; }));
  CHECK(fleet.physics().stats().late_steps == 1);
}

TEST_CASE("two in-process runs of a scenario give the same states, step for step", "[services][physics]") {
  const auto run = [] {
    InProcessFleet fleet(ServiceScenario("patrol.yaml"));
    Probe probe(fleet.Join("probe"));
    REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 300; }));
    probe.Take();
    return probe.fleet_states();
  };
  const auto a = run();
  const auto b = run();
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() >= 300);
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t i = 0; i < a[k].states.size(); ++i) {
      REQUIRE(a[k].states[i].x_m == b[k].states[i].x_m);
      REQUIRE(a[k].states[i].y_m == b[k].states[i].y_m);
      REQUIRE(a[k].states[i].heading_rad == b[k].states[i].heading_rad);
    }
  }
}

TEST_CASE("each boat's state carries the intent of its command of the step before", "[services][physics]") {
  const auto run = [](bool share) {
    InProcessFleet::Options options;
    options.share_intent = share;
    InProcessFleet fleet(ServiceScenario("pair.yaml"), options);
    transport::Bus& bus = fleet.Join("probe");
    auto commands_in = transport::MakeReader(bus, transport::CommandTopicOf("m1"));
    auto fleet_in = transport::MakeReader(bus, transport::kFleetStateTopic);
    std::map<std::uint64_t, msgs::ActuatorCommand> commands;
    std::map<std::uint64_t, msgs::VehicleState> states;
    REQUIRE(fleet.RunUntil([&] {
      for (auto& c : commands_in->Take()) commands[c.step] = c;
      for (auto& f : fleet_in->Take()) states[f.step] = f.states.at(0);
      return states.size() > 40 && commands.size() > 40;
    }));
    return std::make_pair(commands, states);
  };
  const auto [commands, states] = run(true);
  CHECK_FALSE(states.at(0).has_intent);  // nothing answered yet
  for (std::uint64_t k = 1; k <= 40; ++k) {
    INFO("step " << k);
    const msgs::ActuatorCommand& c = commands.at(k - 1);
    const msgs::VehicleState& s = states.at(k);
    REQUIRE(s.vehicle_id == "m1");
    CHECK(c.has_intent);
    CHECK(s.has_intent);
    CHECK(s.intent_vx_mps == c.intent_vx_mps);
    CHECK(s.intent_vy_mps == c.intent_vy_mps);
    // East along its line, at a speed the motorboat asks for (at most its 1.2 m/s cruise).
    CHECK(c.intent_vx_mps > 0.5);
    CHECK(std::hypot(c.intent_vx_mps, c.intent_vy_mps) <= 1.2 + 1e-9);
  }
  const auto [silent_commands, silent_states] = run(false);
  for (const auto& [k, c] : silent_commands) CHECK_FALSE(c.has_intent);
  for (const auto& [k, s] : silent_states) CHECK_FALSE(s.has_intent);
}

TEST_CASE("a command written in another boat's partition is dropped: m2's writer cannot drive m1's hull",
          "[services][physics]") {
  const auto run = [](bool forge) {
    InProcessFleet fleet(ServiceScenario("pair.yaml"));
    Probe probe(fleet.Join("probe"));
    auto forged_out = transport::MakeWriter(fleet.Join("intruder"), transport::CommandTopicOf("m2"));
    REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 50; }));
    if (forge) {
      probe.Take();
      // m1's own last answer, at full astern, claimed for the next steps from m2's partition.
      msgs::ActuatorCommand c = probe.last_command("m1");
      c.thrust_n = -c.thrust_n - 50;
      for (std::uint64_t k = 0; k < 20; ++k) {
        c.step = fleet.physics().step() + k;
        REQUIRE(forged_out->Write(c).ok());
      }
    }
    REQUIRE(fleet.RunToEnd());
    probe.Take();
    return std::make_pair(probe.fleet_states().back(), fleet.physics().stats().foreign_commands);
  };
  const auto [plain, plain_dropped] = run(false);
  const auto [forged, dropped] = run(true);
  CHECK(plain_dropped == 0);
  CHECK(dropped == 20);
  REQUIRE(forged.states.size() == plain.states.size());
  for (std::size_t i = 0; i < plain.states.size(); ++i) {
    CHECK(forged.states[i].x_m == plain.states[i].x_m);
    CHECK(forged.states[i].y_m == plain.states[i].y_m);
  }
}

TEST_CASE("out of lock-step, answers that come after their step are counted, and reported once a boat",
          "[services][physics]") {
  scenario::Scenario s = scenario::LoadScenario(ServiceScenario("pair.yaml")).value();
  s.clock.mode = msgs::ClockMode::kRealTime;
  InProcessFleet fleet(s, {});
  Probe probe(fleet.Join("probe"));
  auto slow_out = transport::MakeWriter(fleet.Join("slow-m1"), transport::CommandTopicOf("m1"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 50; }));
  CHECK(fleet.physics().stats().late_answers == 0);  // the in-process boats answer at once
  probe.Take();
  // m1's answers to three steps that physics has integrated already, as a boat too slow for
  // the clock sends them.
  msgs::ActuatorCommand c = probe.last_command("m1");
  const std::uint64_t now = fleet.physics().step();
  for (std::uint64_t k = 0; k < 3; ++k) {
    c.step = now - 5 + k;
    REQUIRE(slow_out->Write(c).ok());
  }
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= now + 10; }));
  CHECK(fleet.physics().stats().late_answers == 3);
  probe.Take();
  CHECK(probe.Count(msgs::EventKind::kInfo, "m1") == 1);
  CHECK(probe.Count(msgs::EventKind::kInfo, "m2") == 0);
  const msgs::Event* e = probe.FirstEvent(msgs::EventKind::kInfo, "m1", "behind-the-clock");
  REQUIRE(e != nullptr);
  CHECK_THAT(e->detail, Catch::Contains("its answer to step " + std::to_string(now - 5) +
                                        " came after that step had been integrated"));
}

TEST_CASE("a restarted physics waits for a boat's whole history and takes the run up where the boats are",
          "[services][physics]") {
  InProcessFleet fleet(ServiceScenario("pair.yaml"));
  // m1's commands as they were sent, to be sent again by the test standing in for m1.
  transport::Bus& stand_in = fleet.Join("m1-stand-in");
  auto heard = transport::MakeReader(stand_in, transport::CommandTopicOf("m1"));
  Probe probe(fleet.Join("probe"));
  std::map<std::uint64_t, msgs::ActuatorCommand> sent;
  REQUIRE(fleet.RunUntil([&] {
    for (auto& c : heard->Take()) sent[c.step] = c;
    return fleet.physics().step() >= 60;
  }));
  probe.Take();
  const msgs::BoatStatus status = probe.status("m1");
  const std::uint64_t newest = sent.rbegin()->first;
  REQUIRE(newest >= 59);
  // Physics and m1 die. m1 comes back, to the restarted physics, as a writer whose status (of
  // step `newest`) arrives at once and whose history of commands arrives in two parts, as a
  // transient-local history may over DDS: the older part first.
  fleet.Kill("physics");
  fleet.Kill("boat-m1");
  auto status_out = transport::MakeWriter(stand_in, transport::StatusTopicOf("m1"));
  auto commands_out = transport::MakeWriter(stand_in, transport::CommandTopicOf("m1"));
  REQUIRE(status_out->Write(status).ok());
  for (const auto& [step, c] : sent) {
    if (step + 30 > newest && step + 15 <= newest) REQUIRE(commands_out->Write(c).ok());
  }
  fleet.Restart("physics");
  // A second of the restarted physics' waiting: with only the older part, it has not started.
  const auto restarted = fleet.clock().Now();
  fleet.RunUntil([&] { return fleet.clock().Now() - restarted >= std::chrono::seconds(1); });
  CHECK_FALSE(fleet.physics().stats().taken_up_at.has_value());
  for (const auto& [step, c] : sent) {
    if (step + 15 > newest) REQUIRE(commands_out->Write(c).ok());
  }
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().stats().taken_up_at.has_value(); }));
  // Taken up at the newest step both boats answered: m2 runs on from where it was, not 15 steps
  // behind it.
  CHECK(*fleet.physics().stats().taken_up_at + 1 >= newest);
}

}  // namespace
}  // namespace vfleet::test
