// vfleet-shore's logic (services/shore/shore_station.hpp): it numbers each push above whatever
// the boat has accepted or refused, follows the answers, and keeps the fleet's picture.
#include <catch2/catch.hpp>

#include <sstream>

#include "tests/support/in_process_fleet.hpp"

namespace vfleet::test {
namespace {

msgs::Mission Go(const std::string& id, const std::string& name) {
  mission::MissionSpec spec;
  spec.name = name;
  spec.phases.push_back({"run", field::FieldSpec{{{field::GoX{}, {}}}}, {}, {}, false});
  return msgs::Mission{id, 0, spec, {}};
}

TEST_CASE("a status written in another boat's partition is dropped: m2 cannot speak for m1", "[services][shore]") {
  InProcessFleet fleet(ServiceScenario("pair.yaml"));
  auto forged_out = transport::MakeWriter(fleet.Join("intruder"), transport::StatusTopicOf("m2"));
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 20; }));
  // m1's status as m2's writer tells it: another mission, another phase, a resume point the
  // shore would hand m1 if it restarted.
  msgs::BoatStatus forged = fleet.boat("m1").status();
  forged.mission_revision = 7;
  forged.phase = "forged";
  forged.phase_index = 3;
  for (int i = 0; i < 4; ++i) REQUIRE(forged_out->Write(forged).ok());
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 40; }));
  // A station of m1 and m2 (a run's, as vfleet-shore run makes it) and physics dropped them.
  CHECK(fleet.shore().fleet().at("m1").status.phase != "forged");
  CHECK(fleet.shore().fleet().at("m1").status.mission_revision == 1);
  CHECK(fleet.physics().stats().foreign_statuses == 4);
  // A station of m1 alone reads m1's partition only: it never hears the forgery.
  shore::ShoreStation of_m1(fleet.Join("shore-m1"), fleet.clock(), {"m1"});
  REQUIRE(fleet.RunUntil([&] {
    of_m1.Update(nullptr);
    return of_m1.fleet().count("m1") == 1;
  }));
  CHECK(of_m1.fleet().at("m1").status.phase != "forged");
  CHECK(of_m1.fleet().count("m2") == 0);
}

TEST_CASE("the shore numbers a push above what the boat already runs, and hears the answer", "[services][shore]") {
  InProcessFleet fleet(ServiceScenario("solo.yaml"));
  REQUIRE(fleet.RunUntil([&] { return fleet.boat("m1").active_revision() == 1; }));
  fleet.Round();
  // A second station (a user's vfleet-shore push) learns the boat's revision from its status.
  shore::ShoreStation other(fleet.Join("shore-2"), fleet.clock());
  other.Update(nullptr);
  REQUIRE(other.fleet().count("m1") == 1);
  const shore::Sent sent = other.Push({Go("m1", "again")});
  CHECK(sent.at("m1") == 2);
  CHECK(other.Unanswered(sent) == std::vector<std::string>{"m1"});
  REQUIRE(fleet.RunUntil([&] {
    other.Update(nullptr);
    return other.Unanswered(sent).empty();
  }));
  std::ostringstream answers;
  other.ReportAnswers(sent, answers);
  CHECK(answers.str() == "m1: acknowledged mission 'again' revision 2\n");
  std::ostringstream table;
  other.PrintTable(table);
  CHECK_THAT(table.str(), Catch::Contains("m1"));
  CHECK_THAT(table.str(), Catch::Contains("again"));
}

TEST_CASE("a boat nobody hears stays unanswered, and the report says so", "[services][shore]") {
  InProcessFleet fleet(ServiceScenario("solo.yaml"));
  const shore::Sent sent = fleet.shore().Push({Go("ghost", "nobody")});
  CHECK(sent.at("ghost") == 1);
  fleet.RunUntil([] { return false; }, std::chrono::seconds(5));
  CHECK(fleet.shore().Unanswered(sent) == std::vector<std::string>{"ghost"});
  std::ostringstream answers;
  fleet.shore().ReportAnswers(sent, answers);
  CHECK(answers.str() == "ghost: no acknowledgement of revision 1\n");
}

}  // namespace
}  // namespace vfleet::test
