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
