// vfleet-ais broadcast's logic (services/ais_broadcast/broadcaster.hpp): one list per step, a step
// ahead of the clock, holding the scripted obstacles where the scenario puts them at that step's
// time and the fleet's own boats as contacts.
#include <catch2/catch.hpp>

#include <map>

#include <algorithm>
#include <cmath>

#include "services/ais_broadcast/contact_priority.hpp"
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

namespace vfleet::test {
namespace {

msgs::Contact At(const std::string& id, double x, double y, msgs::ContactSource source = msgs::ContactSource::kScripted) {
  msgs::Contact c;
  c.contact_id = id;
  c.source = source;
  c.x_m = x;
  c.y_m = y;
  return c;
}

TEST_CASE("contacts go out fleet first, then each boat's nearest before anyone's farther ones", "[services][ais]") {
  std::vector<msgs::Contact> contacts;
  for (int i = 0; i < 600; ++i) contacts.push_back(At("crowd" + std::to_string(i), 1.0 + 0.01 * i, 0));  // around A
  contacts.push_back(At("far-from-b", 1500, 1000));
  contacts.push_back(At("near-b", 1000, 480));
  contacts.push_back(At("b", 1000, 500, msgs::ContactSource::kFleet));
  const std::vector<Eigen::Vector2d> fleet = {{0, 0}, {1000, 500}};
  const std::vector<std::size_t> order = ais_broadcast::PriorityOrder(contacts, fleet);
  REQUIRE(order.size() == contacts.size());
  CHECK(contacts[order[0]].contact_id == "b");  // the fleet's own first
  // Rank 0 of each boat next: A's nearest of the crowd, and B's nearest although 600 are nearer A.
  CHECK(contacts[order[1]].contact_id == "crowd0");
  CHECK(contacts[order[2]].contact_id == "near-b");
  // B's second nearest (rank 1 for B) comes with A's second: long before the crowd's farthest.
  std::size_t far_at = 0;
  for (std::size_t k = 0; k < order.size(); ++k) far_at = contacts[order[k]].contact_id == "far-from-b" ? k : far_at;
  CHECK(far_at < 10);
  // Every index once.
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) CHECK(sorted[k] == k);
}

TEST_CASE("more contacts than the pages carry: each boat still hears its nearest, and the rest is counted",
          "[services][ais]") {
  scenario::Scenario s = scenario::LoadScenario(ServiceScenario("patrol.yaml")).value();
  // 300 obstacles in a ring 100-400 m from the origin, plus the buoy: 301 + 2 boats > 256.
  for (int i = 0; i < 300; ++i) {
    scenario::ObstacleConfig o;
    o.id = "o" + std::to_string(i);
    const double a = 0.0209 * i, r = 100.0 + i;
    o.start = {r * std::cos(a), r * std::sin(a)};
    s.obstacles.push_back(o);
  }
  InProcessFleet::Options options;
  options.contact_pages = 1;
  InProcessFleet fleet(s, options);
  auto lists = transport::MakeReader(fleet.Join("probe"), transport::kContactListTopic);
  REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 30; }));
  fleet.Round();
  bool checked = false;
  for (auto& l : lists->Take()) {
    if (l.step != 30) continue;
    checked = true;
    CHECK(l.pages == 1);
    CHECK(l.contacts.size() == msgs::kMaxContacts);
    CHECK(l.overflow == 301 + 2 - msgs::kMaxContacts);
    bool buoy = false;
    for (const auto& c : l.contacts) buoy = buoy || c.contact_id == "buoy";
    CHECK(buoy);  // 40 m from the boats: among the nearest
  }
  CHECK(checked);
  // Each boat's nearest contact, as it reports it, is the true nearest of the step.
  for (const std::string id : {"m1", "s1"}) {
    const msgs::BoatStatus& st = fleet.boat(id).status();
    INFO(id << " reports " << st.nearest_contact << " at " << st.nearest_contact_m << " m");
    CHECK(!st.nearest_contact.empty());
    CHECK(st.nearest_contact_m < 100);  // the buoy or the other boat, never one of the far ring
  }
}

}  // namespace
}  // namespace vfleet::test
