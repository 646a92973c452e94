// The launcher's recorder (services/launch/recorder.hpp) on the in-process fleet: what it keeps
// of the events, each writer's read in that writer's partition.
#include <catch2/catch.hpp>

#include <algorithm>

#include "common/transport/memory/memory_bus.hpp"
#include "services/launch/recorder.hpp"
#include "tests/support/in_process_fleet.hpp"

namespace vfleet::test {
namespace {

msgs::Event EventOf(const std::string& source, msgs::EventKind kind, const std::string& subject) {
  msgs::Event e;
  e.kind = kind;
  e.source = source;
  e.subject = subject;
  e.other = "m2";
  e.detail = "written by m2's partition";
  return e;
}

bool Recorded(const launch::Record& r, const std::string& source, msgs::EventKind kind) {
  return std::any_of(r.events.begin(), r.events.end(), [&](const msgs::Event& e) {
    return e.source == source && e.kind == kind && e.detail == "written by m2's partition";
  });
}

TEST_CASE("an event written in a boat's partition under another source is dropped: m2 cannot report a collision as physics",
          "[services][launch]") {
  InProcessFleet fleet(ServiceScenario("pair.yaml"));
  launch::Recorder recorder(fleet.Join("launch"), fleet.scenario().BoatIds());
  recorder.Know("m1");
  recorder.Know("m2");
  auto m2_events = transport::MakeWriter(fleet.Join("intruder"), transport::EventTopicOf("m2"));
  launch::Record record;
  REQUIRE(fleet.RunUntil([&] {
    recorder.Take(record, nullptr);
    return fleet.physics().step() >= 10;
  }));
  // A collision in physics' name, a phase in m1's, and m2's own note.
  REQUIRE(m2_events->Write(EventOf("physics", msgs::EventKind::kCollision, "m1")).ok());
  REQUIRE(m2_events->Write(EventOf("m1", msgs::EventKind::kPhaseChange, "m1")).ok());
  REQUIRE(m2_events->Write(EventOf("m2", msgs::EventKind::kInfo, "m2")).ok());
  REQUIRE(fleet.RunUntil([&] {
    recorder.Take(record, nullptr);
    return Recorded(record, "m2", msgs::EventKind::kInfo);
  }));
  CHECK_FALSE(Recorded(record, "physics", msgs::EventKind::kCollision));
  CHECK_FALSE(Recorded(record, "m1", msgs::EventKind::kPhaseChange));
  CHECK(recorder.foreign_samples() == 2);
  // The boats' own events (their missions accepted) are recorded as ever.
  CHECK(std::count_if(record.events.begin(), record.events.end(), [](const msgs::Event& e) {
          return e.kind == msgs::EventKind::kMissionAccepted;
        }) == 2);
}

TEST_CASE("the launcher's record names the steps whose fleet state it did not hear, before the first heard too",
          "[services][launch]") {
  transport::memory::MemoryDomain domain;
  auto physics_bus = domain.Join("physics");
  auto launcher_bus = domain.Join("launch");
  launch::Recorder recorder(*launcher_bus, {"m1"});
  auto states = transport::MakeWriter(*physics_bus, transport::kFleetStateTopic);
  launch::Record record;
  const auto write = [&](std::uint64_t step) {
    msgs::FleetState f;
    f.step = step;
    f.stamp_ns = step * 100'000'000ULL;
    REQUIRE(states->Write(f).ok());
  };
  for (std::uint64_t step : {2, 3, 4, 7}) write(step);
  recorder.Take(record, nullptr);
  // A restarted physics publishes again the step it takes the run up at: not a gap, not kept twice.
  for (std::uint64_t step : {7, 8, 12}) write(step);
  recorder.Take(record, nullptr);
  using Range = std::pair<std::uint64_t, std::uint64_t>;
  CHECK(record.missed_state_steps == std::vector<Range>{{0, 1}, {5, 6}, {9, 11}});
  CHECK(record.last_state_step == 12u);
}

}  // namespace
}  // namespace vfleet::test
