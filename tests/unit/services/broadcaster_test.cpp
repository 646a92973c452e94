// vfleet-ais broadcast's logic (services/ais_broadcast/broadcaster.hpp): one list per step, a step
// ahead of the clock, holding the scripted obstacles where the scenario puts them at that step's
// time and the fleet's own boats as contacts.
#include <catch2/catch.hpp>

#include <map>

#include <algorithm>
#include <cmath>
#include <random>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "common/transport/memory/memory_bus.hpp"
#include "services/ais_broadcast/broadcaster.hpp"
#include "services/ais_broadcast/contact_priority.hpp"
#include "tests/support/in_process_fleet.hpp"
#include "tests/support/probe.hpp"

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

// The order as contact_priority.hpp defines it, written the plain way: per boat a stable sort of
// the contacts by distance, ranked to RankDepth, then a stable sort by (fleet first, best rank,
// nearest).
std::vector<std::size_t> PlainPriorityOrder(const std::vector<msgs::Contact>& contacts,
                                            const std::vector<Eigen::Vector2d>& fleet) {
  const std::size_t n = contacts.size();
  const auto own = [&](std::size_t i) { return contacts[i].source == msgs::ContactSource::kFleet; };
  std::vector<std::size_t> rank(n, SIZE_MAX), order;
  std::vector<double> nearest(n, INFINITY), d2(n);
  for (const Eigen::Vector2d& boat : fleet) {
    order.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (own(i)) continue;
      const double dx = contacts[i].x_m - boat.x(), dy = contacts[i].y_m - boat.y();
      d2[i] = dx * dx + dy * dy;
      nearest[i] = std::min(nearest[i], d2[i]);
      order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d2[a] < d2[b]; });
    const std::size_t depth = std::min(order.size(), ais_broadcast::RankDepth(order.size(), fleet.size()));
    for (std::size_t r = 0; r < depth; ++r) rank[order[r]] = std::min(rank[order[r]], r);
  }
  order.resize(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (own(a) != own(b)) return own(a);
    if (rank[a] != rank[b]) return rank[a] < rank[b];
    return nearest[a] < nearest[b];
  });
  return order;
}

TEST_CASE("the priority order is the plain definition's, ties included, and keeps each boat's nearest in an overflow",
          "[services][ais]") {
  std::mt19937 draw(17);
  for (int trial = 0; trial < 40; ++trial) {
    CAPTURE(trial);
    // Whole metres on a small grid: many contacts at exactly the same distance from a boat.
    std::uniform_int_distribution<int> coordinate(-20, 20);
    std::vector<msgs::Contact> contacts;
    const int count = 1 + trial * 25;
    for (int i = 0; i < count; ++i) {
      contacts.push_back(At("c" + std::to_string(i), coordinate(draw), coordinate(draw),
                            i % 7 == 3 ? msgs::ContactSource::kFleet : msgs::ContactSource::kScripted));
    }
    // Every other trial the fleet is far from its contacts, so that every boat ranks them alike
    // and most are in no boat's ranked depth.
    const double away = trial % 2 == 0 ? 0.0 : 1000.0;
    std::vector<Eigen::Vector2d> fleet;
    for (int b = 0; b < 1 + trial % 9; ++b) fleet.emplace_back(away + coordinate(draw), coordinate(draw));
    const std::vector<std::size_t> order = ais_broadcast::PriorityOrder(contacts, fleet);
    CHECK(order == PlainPriorityOrder(contacts, fleet));
    // What it is for: after the fleet's own entries, each boat's r-th nearest comes within the
    // first (r + 1) x boats, so room for C contacts keeps every boat's C / boats nearest.
    std::vector<std::size_t> at(order.size()), others;
    for (std::size_t k = 0; k < order.size(); ++k) at[order[k]] = k;
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (contacts[i].source != msgs::ContactSource::kFleet) others.push_back(i);
    }
    const std::size_t own = contacts.size() - others.size();
    for (const Eigen::Vector2d& boat : fleet) {
      std::vector<std::size_t> nearest_first = others;
      const auto d2 = [&](std::size_t i) { return (Eigen::Vector2d(contacts[i].x_m, contacts[i].y_m) - boat).squaredNorm(); };
      std::stable_sort(nearest_first.begin(), nearest_first.end(), [&](std::size_t a, std::size_t b) { return d2(a) < d2(b); });
      const std::size_t depth = std::min(others.size(), ais_broadcast::RankDepth(others.size(), fleet.size()));
      for (std::size_t r = 0; r < depth; ++r) CHECK(at[nearest_first[r]] < own + (r + 1) * fleet.size());
    }
  }
  // A position gone wrong counts as infinitely far: the order is still complete and defined.
  std::vector<msgs::Contact> contacts = {At("a", 1, 0), At("lost", NAN, 0), At("b", 2, 0)};
  const auto order = ais_broadcast::PriorityOrder(contacts, {{0, 0}, {INFINITY, 0}});
  CHECK(order == std::vector<std::size_t>{0, 2, 1});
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

namespace vfleet::test {
namespace {

// Traffic heard on the UDP port is aged on the broadcaster's clock: it goes out as seen when it
// was heard (so that boats carry it on for that long), then stale, then not at all.
TEST_CASE("traffic heard on the UDP port goes out with its age, then stale, then forgotten", "[services][ais]") {
  transport::memory::MemoryDomain domain;
  ManualClock clock;
  std::unique_ptr<transport::Bus> ais_bus = domain.Join("ais");
  std::unique_ptr<transport::Bus> probe = domain.Join("probe");
  scenario::Scenario s;
  s.ais.udp_port = 29113;  // this test's own port, on 127.0.0.1
  s.ais.stale_after_s = 10;
  ais_broadcast::Broadcaster broadcaster(s, *ais_bus, "ais", clock);
  std::string error;
  REQUIRE(broadcaster.Open(error));
  auto clock_out = transport::MakeWriter(*probe, transport::kSimClockTopic);
  auto lists = transport::MakeReader(*probe, transport::kContactListTopic);

  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  REQUIRE(fd >= 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(29113);
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const std::string report = "!AIVDM,1,1,,A,16SteH0P00Jt63hHaa6SagvJ087r,0*42\r\n";  // MMSI 440348000
  REQUIRE(sendto(fd, report.data(), report.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to) ==
          static_cast<ssize_t>(report.size()));
  close(fd);
  for (int i = 0; i < 5000 && broadcaster.real_contacts() == 0; ++i) broadcaster.Spin(std::chrono::milliseconds(1));
  REQUIRE(broadcaster.real_contacts() == 1);

  // The contact in the list of `step` once the clock has advanced by `after`.
  std::uint64_t step = 1000;
  const auto heard_after = [&](std::chrono::seconds after) -> std::optional<msgs::Contact> {
    clock.Advance(after);
    step += 10;
    msgs::SimClock tick;
    tick.step = step;
    tick.stamp_ns = step * 100'000'000ULL;
    tick.mode = msgs::ClockMode::kRealTime;
    REQUIRE(clock_out->Write(tick));
    broadcaster.Spin(std::chrono::milliseconds(0));
    std::optional<msgs::Contact> found;
    for (auto& l : lists->Take()) {
      if (l.step != step) continue;
      for (auto& c : l.contacts) {
        if (c.contact_id == "440348000") found = c;
      }
    }
    return found;
  };
  const auto fresh = heard_after(std::chrono::seconds(4));
  REQUIRE(fresh);
  CHECK(fresh->source == msgs::ContactSource::kAis);
  CHECK_FALSE(fresh->stale);
  CHECK(fresh->seen_ns == step * 100'000'000ULL - 4'000'000'000ULL);  // heard 4 s before the step
  const auto old = heard_after(std::chrono::seconds(7));  // 11 s: beyond stale_after_s
  REQUIRE(old);
  CHECK(old->stale);
  CHECK_FALSE(heard_after(std::chrono::seconds(900)));  // silent for longer than forget_after
  CHECK(broadcaster.real_contacts() == 0);
}

}  // namespace
}  // namespace vfleet::test

namespace vfleet::test {
namespace {

// A contact range (scenario ais.range_m): each boat gets a list of its own, of the reports near
// it, and steers exactly as it does when it hears every contact, as long as the range is wider
// than its fields reach (repel_contacts range_m 60 here).
TEST_CASE("with a contact range each boat hears only the reports near it, and steers exactly as when it heard all",
          "[services][ais]") {
  scenario::Scenario s = scenario::LoadScenario(ServiceScenario("patrol.yaml")).value();
  // A ring of 40 obstacles 500 to 900 m out, far from both boats all run long, and one that comes
  // in from 300 m east along the motorboat's track, into its range and past it.
  for (int i = 0; i < 40; ++i) {
    scenario::ObstacleConfig o;
    o.id = "ring" + std::to_string(i);
    const double a = 0.157 * i, r = 500.0 + 10 * i;
    o.start = {r * std::cos(a), r * std::sin(a)};
    s.obstacles.push_back(o);
  }
  scenario::ObstacleConfig incoming;
  incoming.id = "incoming";
  incoming.radius_m = 2;
  incoming.start = {300, 3};
  incoming.velocity = {-4, 0};
  s.obstacles.push_back(incoming);
  const std::size_t all = s.obstacles.size() + s.boats.size();

  struct Run {
    std::vector<msgs::FleetState> states;
    std::map<std::string, std::map<std::uint64_t, msgs::ContactList>> own;  // by boat, by step
    std::map<std::uint64_t, msgs::ContactList> every;
  };
  const auto run = [&](double range_m) {
    scenario::Scenario ranged = s;
    ranged.ais.range_m = range_m;
    InProcessFleet fleet(ranged, {});
    transport::Bus& bus = fleet.Join("probe");
    Probe probe(bus);
    auto every = transport::MakeReader(bus, transport::kContactListTopic);
    auto m1 = transport::MakeReader(bus, transport::BoatContactsTopicOf("m1"));
    auto s1 = transport::MakeReader(bus, transport::BoatContactsTopicOf("s1"));
    REQUIRE(fleet.RunUntil([&] { return fleet.physics().step() >= 700; }));
    Run r;
    probe.Take();
    r.states = probe.fleet_states();
    for (auto& l : every->Take()) r.every[l.step] = l;
    for (auto& l : m1->Take()) r.own["m1"][l.step] = l;
    for (auto& l : s1->Take()) r.own["s1"][l.step] = l;
    return r;
  };
  const Run heard_all = run(0);
  const Run near_only = run(150);

  // Without a range there are no lists of the boats' own; with one, a list a step for each boat.
  // The list of every contact says the range too (for readers of it that draw a boat's picture).
  CHECK(heard_all.own.empty());
  REQUIRE_FALSE(near_only.every.empty());
  for (const auto& [step, l] : heard_all.every) REQUIRE(l.range_m == 0);
  for (const auto& [step, l] : near_only.every) REQUIRE(l.range_m == 150);
  REQUIRE(near_only.own.size() == 2);
  for (const auto& [id, lists] : near_only.own) {
    INFO(id);
    REQUIRE(lists.size() >= 700);
    for (const auto& [step, l] : lists) {
      INFO("step " << step);
      REQUIRE(l.recipient_id == id);
      REQUIRE(l.range_m == 150);
      REQUIRE(l.pages == 1);
      for (const auto& c : l.contacts) REQUIRE(c.contact_id.rfind("ring", 0) != 0);  // never one of the far ring
    }
  }
  const auto holds = [](const msgs::ContactList& l, const std::string& id) {
    return std::any_of(l.contacts.begin(), l.contacts.end(), [&](const msgs::Contact& c) { return c.contact_id == id; });
  };
  const auto& m1 = near_only.own.at("m1");
  CHECK(holds(m1.at(10), "buoy"));
  CHECK_FALSE(holds(m1.at(10), "incoming"));  // 340 m away at the start
  CHECK(holds(m1.at(600), "incoming"));       // 60 s later, 60 m east of the origin
  // The list of every contact still holds every one, for physics and the recorder.
  REQUIRE(near_only.every.count(600) == 1);
  CHECK(near_only.every.at(600).contacts.size() == all);
  CHECK(near_only.every.at(600).recipient_id.empty());

  // The same states, bit for bit; and not by chance: a range narrower than the field's reach
  // changes them (the incoming obstacle and the buoy repel the motorboat from 60 m).
  const Run too_narrow = run(40);
  bool differs = false;
  for (std::size_t k = 0; k < std::min(heard_all.states.size(), too_narrow.states.size()); ++k) {
    for (std::size_t i = 0; i < heard_all.states[k].states.size(); ++i) {
      differs = differs || heard_all.states[k].states[i].x_m != too_narrow.states[k].states[i].x_m;
    }
  }
  CHECK(differs);
  REQUIRE(heard_all.states.size() == near_only.states.size());
  REQUIRE(heard_all.states.size() >= 700);
  for (std::size_t k = 0; k < heard_all.states.size(); ++k) {
    for (std::size_t i = 0; i < heard_all.states[k].states.size(); ++i) {
      const auto& a = heard_all.states[k].states[i];
      const auto& b = near_only.states[k].states[i];
      INFO("step " << heard_all.states[k].step << " boat " << a.vehicle_id);
      REQUIRE(a.x_m == b.x_m);
      REQUIRE(a.y_m == b.y_m);
      REQUIRE(a.heading_rad == b.heading_rad);
    }
  }
}

}  // namespace
}  // namespace vfleet::test
