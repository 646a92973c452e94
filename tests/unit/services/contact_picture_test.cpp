// A boat's picture of the vessels around it from degraded inputs: one vessel from two sources,
// reports stamped in the future or the far past, a feed that hears the fleet too.
#include <catch2/catch.hpp>

#include <cmath>

#include "services/boat/contact_picture.hpp"

namespace vfleet::boat {
namespace {

constexpr std::uint64_t kSecond = 1'000'000'000ULL;

msgs::Contact Report(const std::string& id, double x, double y, double course_rad, double speed, std::uint64_t seen_ns) {
  msgs::Contact c;
  c.contact_id = id;
  c.x_m = x;
  c.y_m = y;
  c.course_rad = course_rad;
  c.speed_mps = speed;
  c.seen_ns = seen_ns;
  return c;
}

msgs::ContactList ListOf(const std::string& source, std::vector<msgs::Contact> contacts) {
  msgs::ContactList l;
  l.source_id = source;
  l.contacts = std::move(contacts);
  return l;
}

msgs::FleetState Fleet() {
  msgs::FleetState f;
  msgs::VehicleState me;
  me.vehicle_id = "m1";
  msgs::VehicleState other;
  other.vehicle_id = "m2";
  other.x_m = 50;
  other.vx_mps = 1;
  f.states = {me, other};
  return f;
}

const mission::ContactView* Find(const ContactPicture& p, const std::string& id) {
  for (const auto& v : p.views) {
    if (v.id == id) return &v;
  }
  return nullptr;
}

TEST_CASE("the fleet's own boats come from the fleet state, not from a feed that hears them", "[services][contacts]") {
  const msgs::ContactList feed = ListOf("ais", {Report("m2", 999, 999, 0, 0, 10 * kSecond), Report("m1", 1, 1, 0, 0, 10 * kSecond)});
  const ContactPicture p = PictureContacts("m1", Fleet(), {&feed}, 10 * kSecond, {});
  REQUIRE(p.views.size() == 1);  // m2 once, itself never
  CHECK(p.views[0].id == "m2");
  CHECK(p.views[0].position.x() == 50);
  CHECK(p.live[0].uncertainty_m == 0);
}

TEST_CASE("a fleet boat's intent, as physics passed it on, goes to the live nodes and the conditions",
          "[services][contacts]") {
  msgs::FleetState fleet = Fleet();
  const ContactPicture none = PictureContacts("m1", fleet, {}, 0, {});
  REQUIRE(none.live.size() == 1);
  CHECK_FALSE(none.live[0].has_intent);
  CHECK_FALSE(Find(none, "m2")->has_intent);
  fleet.states[1].has_intent = true;
  fleet.states[1].intent_vx_mps = -0.5;
  fleet.states[1].intent_vy_mps = 1.25;
  const ContactPicture with = PictureContacts("m1", fleet, {}, 0, {});
  REQUIRE(with.live.size() == 1);
  CHECK(with.live[0].has_intent);
  CHECK(with.live[0].intent == field::Vec2(-0.5, 1.25));
  CHECK(with.live[0].velocity == field::Vec2(1, 0));  // how it moves stays what physics measured
  const mission::ContactView* view = Find(with, "m2");
  REQUIRE(view);
  CHECK(view->has_intent);
  CHECK(view->intent == Eigen::Vector2d(-0.5, 1.25));
  CHECK(view->speed_mps == 1);
}

TEST_CASE("one vessel from two sources is one contact: the freshest report", "[services][contacts]") {
  const msgs::ContactList scripted = ListOf("obstacles", {Report("zodiac", 100, 0, 0, 0, 9 * kSecond)});
  const msgs::ContactList feed = ListOf("ais", {Report("zodiac", 103, 0, 0, 0, 10 * kSecond)});
  for (const auto& lists : {std::vector<const msgs::ContactList*>{&scripted, &feed},
                            std::vector<const msgs::ContactList*>{&feed, &scripted}}) {
    const ContactPicture p = PictureContacts("m1", Fleet(), lists, 10 * kSecond, {});
    REQUIRE(p.views.size() == 2);
    const mission::ContactView* z = Find(p, "zodiac");
    REQUIRE(z != nullptr);
    CHECK(z->position.x() == 103);
  }
}

TEST_CASE("a report is carried on to the state's time, and counts as closer the older it is", "[services][contacts]") {
  const msgs::ContactList feed = ListOf("ais", {Report("ship", 0, 100, M_PI / 2, 2.0, 7 * kSecond)});
  ContactPolicy policy;
  policy.uncertainty_mps = 1.5;
  const ContactPicture p = PictureContacts("m1", Fleet(), {&feed}, 10 * kSecond, policy);
  const mission::ContactView* ship = Find(p, "ship");
  REQUIRE(ship != nullptr);
  CHECK(ship->position.x() == Approx(0).margin(1e-9));
  CHECK(ship->position.y() == Approx(106));  // 3 s at 2 m/s north
  CHECK(p.live.back().uncertainty_m == Approx(4.5));
}

TEST_CASE("a report stamped after the state is taken as of the state, and one from the far past is left out and counted",
          "[services][contacts]") {
  const msgs::ContactList feed = ListOf("ais", {Report("ahead", 0, 100, 0, 5.0, 3600 * kSecond),
                                                Report("ancient", 0, -100, 0, 5.0, 1 * kSecond),
                                                Report("recent", 0, -50, 0, 0.0, 500 * kSecond)});
  const ContactPicture p = PictureContacts("m1", Fleet(), {&feed}, 600 * kSecond, {});
  const mission::ContactView* ahead = Find(p, "ahead");
  REQUIRE(ahead != nullptr);
  CHECK(ahead->position.x() == 0);  // not wound back along its course
  CHECK(p.live[Find(p, "ahead") - p.views.data()].uncertainty_m == 0);
  CHECK(Find(p, "ancient") == nullptr);  // 599 s old: beyond the default 120 s
  CHECK(Find(p, "recent") != nullptr);   // 100 s old
  CHECK(p.too_old == 1);
}

TEST_CASE("a contact the broadcaster marks stale is not in the picture", "[services][contacts]") {
  msgs::Contact lost = Report("lost", 0, 10, 0, 0, 10 * kSecond);
  lost.stale = true;
  const msgs::ContactList feed = ListOf("ais", {lost});
  CHECK(PictureContacts("m1", Fleet(), {&feed}, 10 * kSecond, {}).views.size() == 1);
}

}  // namespace
}  // namespace vfleet::boat

namespace vfleet::boat {
namespace {

TEST_CASE("with a contact range, reports farther than it from the boat are left out, before the freshest is chosen",
          "[services][contacts]") {
  msgs::FleetState fleet = Fleet();
  fleet.states[0].x_m = 100;  // m1 at (100, 0)
  ContactPolicy policy;
  policy.range_m = 50;
  // "near" is reported twice: inside the range, and later outside it. The later report must not
  // win and then go: whether the broadcaster sent it depends on how late it heard the fleet.
  const msgs::ContactList feed = ListOf(
      "ais", {Report("edge", 150, 0, 0, 0, 10 * kSecond), Report("beyond", 150.001, 0, 0, 0, 10 * kSecond),
              Report("near", 120, 10, 0, 0, 9 * kSecond), Report("far", 100, -400, 0, 0, 10 * kSecond),
              Report("near", 100, 60, 0, 0, 10 * kSecond)});
  const ContactPicture p = PictureContacts("m1", fleet, {&feed}, 10 * kSecond, policy);
  CHECK(Find(p, "m2") != nullptr);  // the fleet's own boats come from the fleet state, in range or not
  CHECK(Find(p, "edge") != nullptr);  // exactly at the range: in
  CHECK(Find(p, "beyond") == nullptr);
  CHECK(Find(p, "far") == nullptr);
  const mission::ContactView* near = Find(p, "near");
  REQUIRE(near != nullptr);
  CHECK(near->position.x() == 120);  // the report in range
  CHECK(p.views.size() == p.live.size());
  // Without a range every report counts, and the freshest of "near" wins.
  const ContactPicture all = PictureContacts("m1", fleet, {&feed}, 10 * kSecond, {});
  CHECK(Find(all, "far") != nullptr);
  REQUIRE(Find(all, "near") != nullptr);
  CHECK(Find(all, "near")->position.y() == 60);
}

}  // namespace
}  // namespace vfleet::boat
