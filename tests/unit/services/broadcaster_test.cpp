// vfleet-ais broadcast's logic (services/ais_broadcast/broadcaster.hpp): one list per step, a step
// ahead of the clock, holding the scripted obstacles where the scenario puts them at that step's
// time and the fleet's own boats as contacts.
#include <catch2/catch.hpp>

#include <map>

#include "tests/support/in_process_fleet.hpp"

namespace vfleet::test {
namespace {

TEST_CASE("the broadcaster publishes each step's list, the next step's ahead", "[services][ais]") {
  InProcessFleet fleet(ServiceScenario("patrol.yaml"));
  REQUIRE(fleet.has_broadcaster());
  auto lists = transport::MakeReader(fleet.Join("probe"), transport::kContactListTopic);
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 50; }));
  fleet.Round();  // the broadcaster hears step 50's clock
  std::map<std::uint64_t, msgs::ContactList> by_step;
  for (auto& l : lists->Take()) {
    CHECK(by_step.count(l.step) == 0);  // one list per step
    by_step[l.step] = l;
  }
  // Steps 0..50 at least, and the next one already there when physics is at 50.
  REQUIRE(by_step.size() >= 52);
  for (std::uint64_t k = 0; k < 52; ++k) REQUIRE(by_step.count(k) == 1);
  const msgs::ContactList& at50 = by_step.at(50);
  CHECK(at50.source_id == "ais");
  CHECK(at50.stamp_ns == 5'000'000'000ULL);
  bool buoy = false, m1 = false;
  for (const auto& c : at50.contacts) {
    if (c.contact_id == "buoy") {
      buoy = true;
      CHECK(c.source == msgs::ContactSource::kScripted);
      CHECK(c.x_m == 0);
      CHECK(c.y_m == 40);
    }
    if (c.contact_id == "m1") {
      m1 = true;
      CHECK(c.source == msgs::ContactSource::kFleet);
    }
  }
  CHECK(buoy);
  CHECK(m1);
}

}  // namespace
}  // namespace vfleet::test
