// The launcher's recorder (services/launch/recorder.hpp) on the in-process fleet: what it keeps
// of the events, each writer's read in that writer's partition.
#include <catch2/catch.hpp>

#include <algorithm>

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

}  // namespace
}  // namespace vfleet::test
