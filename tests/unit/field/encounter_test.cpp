// Predicted encounters: closest approach, the COLREGs situation and duty, and what
// predict_contacts and colregs make of them in a field.
#include <catch2/catch.hpp>

#include <vector>

#include "common/core/angles.hpp"
#include "common/field/encounter.hpp"
#include "common/field/interpret.hpp"
#include "common/field/ops/rotate.hpp"
#include "tests/unit/field/field_test_support.hpp"

namespace vfleet::field::test {
namespace {

Vessel Heading(double x, double y, double course_deg, double speed, bool sailboat = false) {
  const double a = DegToRad(course_deg);
  return {Vec2(x, y), speed * Vec2(std::cos(a), std::sin(a)), a, sailboat};
}

TEST_CASE("closest approach: when and how close two straight courses pass", "[field][encounter]") {
  const Approach head_on = ClosestApproach({0, 0}, {2, 0}, {100, 3}, {-5, 0});
  CHECK(head_on.in_s == Approx(100.0 / 7));
  CHECK(head_on.distance_m == Approx(3));
  const Approach crossing = ClosestApproach({0, 0}, {1, 0}, {50, -50}, {0, 1});  // meet at (50, 0) at t = 50
  CHECK(crossing.in_s == Approx(50));
  CHECK(crossing.distance_m == Approx(0).margin(1e-9));
  const Approach opening = ClosestApproach({0, 0}, {1, 0}, {-30, 40}, {-1, 0});
  CHECK(opening.in_s == 0);
  CHECK(opening.distance_m == Approx(50));
  const Approach alike = ClosestApproach({0, 0}, {1, 1}, {10, 0}, {1, 1});  // no relative motion
  CHECK(alike.in_s == 0);
  CHECK(alike.distance_m == Approx(10));
}

TEST_CASE("the situation towards another vessel, rules 13 to 15", "[field][encounter]") {
  const Vessel own = Heading(0, 0, 0, 2);  // eastbound
  CHECK(Classify(own, Heading(200, 5, 180, 2)) == Encounter::kHeadOn);
  CHECK(Classify(own, Heading(100, -100, 90, 2)) == Encounter::kCrossingGiveWay);  // from starboard
  CHECK(Classify(own, Heading(100, 100, -90, 2)) == Encounter::kCrossingStandOn);  // from port
  CHECK(Classify(own, Heading(50, 2, 0, 0.5)) == Encounter::kOvertaking);
  CHECK(Classify(own, Heading(-50, 2, 0, 3)) == Encounter::kOvertaken);
  CHECK(Classify(own, Heading(-50, 0, 180, 2)) == Encounter::kNone);   // astern and opening
  CHECK(Classify(own, Heading(100, 0, 0, 0.1)) == Encounter::kNone);   // not under way: an obstacle
  // Ahead on a reciprocal course, but far off to port: a crossing, not head on.
  CHECK(Classify(own, Heading(100, 100, 180, 2)) == Encounter::kCrossingStandOn);
  // A vessel at rest still has a heading: its bow tells the sectors.
  CHECK(Classify(Heading(0, 0, 90, 0), Heading(100, 0, 180, 2)) == Encounter::kCrossingGiveWay);
}

TEST_CASE("duties: power-driven, sailing (rule 12) and one of each (rule 18)", "[field][encounter]") {
  const double from_north = DegToRad(90);
  // Power-driven: give way to starboard, stand on to port; both give way head on.
  CHECK(DutyTowards(Heading(0, 0, 0, 2), Heading(100, -100, 90, 2), false, 0) == Duty::kGiveWay);
  CHECK(DutyTowards(Heading(0, 0, 0, 2), Heading(100, 100, -90, 2), false, 0) == Duty::kStandOn);
  CHECK(DutyTowards(Heading(0, 0, 0, 2), Heading(200, 0, 180, 2), false, 0) == Duty::kGiveWay);
  // Two sailboats, wind from the north. Eastbound has the wind on its port side (port tack),
  // westbound on its starboard side: the port tack gives way, whichever side the other is on.
  const Vessel port_tack = Heading(0, 0, 0, 2, true);
  const Vessel starboard_tack_from_port = Heading(100, 100, -135, 2, true);
  CHECK(SailGivesWay(port_tack, starboard_tack_from_port, from_north));
  CHECK(DutyTowards(port_tack, starboard_tack_from_port, true, from_north) == Duty::kGiveWay);
  CHECK(DutyTowards(starboard_tack_from_port, port_tack, true, from_north) == Duty::kStandOn);
  // Same tack: the windward one (further north) keeps clear.
  const Vessel windward = Heading(0, 50, -20, 2, true);
  const Vessel leeward = Heading(100, 0, 0, 1, true);  // also the wind on its port side
  CHECK(SailGivesWay(windward, leeward, from_north));
  CHECK_FALSE(SailGivesWay(leeward, windward, from_north));
  // Without a measured wind, two sailboats fall back on the power-driven rules.
  CHECK(DutyTowards(port_tack, starboard_tack_from_port, false, 0) == Duty::kStandOn);
  // Rule 18: power gives way to sail, even when the sailboat comes from its port side.
  CHECK(DutyTowards(Heading(0, 0, 0, 2), Heading(100, 100, -90, 2, true), true, from_north) == Duty::kGiveWay);
  CHECK(DutyTowards(Heading(0, 0, 0, 2, true), Heading(100, -100, 90, 2), true, from_north) == Duty::kStandOn);
  // Overtaking comes first: a sailboat overtaking a motorboat keeps clear of it.
  CHECK(DutyTowards(Heading(-50, 0, 0, 3, true), Heading(0, 0, 0, 1), true, from_north) == Duty::kGiveWay);
}

TEST_CASE("the turn side: starboard for power, bearing away for sail", "[field][encounter]") {
  CHECK(TurnSide(Heading(0, 0, 0, 2), true, DegToRad(90)) == 1.0);
  CHECK(TurnSide(Heading(0, 0, 0, 2, true), true, DegToRad(90)) == 1.0);    // wind on port: away is starboard
  CHECK(TurnSide(Heading(0, 0, 0, 2, true), true, DegToRad(-90)) == -1.0);  // wind on starboard: away is port
  CHECK(TurnSide(Heading(0, 0, 0, 2, true), false, 0) == 1.0);
}

struct Scene {
  std::vector<LiveContact> contacts;
  EvalContext ctx;
  explicit Scene(std::vector<LiveContact> c, Vec2 own_velocity = {2, 0}) : contacts(std::move(c)) {
    ctx.contacts = contacts.data();
    ctx.contact_count = contacts.size();
    ctx.has_own_motion = true;
    ctx.own_velocity = own_velocity;
    ctx.own_heading_rad = std::atan2(own_velocity.y(), own_velocity.x());
  }
};

LiveContact Moving(Vec2 p, Vec2 v, double radius = 0.0) { return {p, 0.0, v, radius, false}; }

// The closest-approach push of the docs, written out for one contact of a scene: magnitude
// (1 - t/horizon) k / max(miss - u, 1), along `direction` (unit).
Vec2 Push(const Scene& s, const LiveContact& c, double k, double horizon, const Vec2& direction) {
  const Approach a = ClosestApproach({0, 0}, s.ctx.own_velocity, c.position, c.velocity);
  return (1 - a.in_s / horizon) * k / std::max(a.distance_m - c.uncertainty_m - c.radius_m, 1.0) * direction;
}
Vec2 RepelNow(const LiveContact& c, double k) {  // the current position, in range
  const Vec2 d = -c.position;
  return k / (d.norm() - c.radius_m) * d.normalized();
}

TEST_CASE("predict_contacts: a contact also pushes at its closest approach", "[field][encounter]") {
  const std::string plain = "{repel_contacts: {k: 100, range_m: 150}}";
  const std::string predictive = "{predict_contacts: {horizon_s: 60, of: " + plain + "}}";
  // Head on, 300 m off, closing at 7 m/s: out of range now, closest in 300/7 = 42.9 s, 10 m
  // to port: the push is to starboard (south), away from where the contact will pass.
  Scene scene({Moving({300, 10}, {-5, 0})});
  CHECK(FieldOf(plain).Evaluate({0, 0}, scene.ctx) == Vec2(0, 0));
  const Vec2 v = FieldOf(predictive).Evaluate({0, 0}, scene.ctx);
  CHECK(Near(v, Vec2(0, -(1 - 300.0 / 7 / 60) * 100 / 10), 1e-12));
  // Dead ahead (no miss to open), straight back along own course.
  Scene dead_ahead({Moving({300, 0}, {-5, 0})});
  CHECK(Near(FieldOf(predictive).Evaluate({0, 0}, dead_ahead.ctx), Vec2(-(1 - 300.0 / 7 / 60) * 100, 0), 1e-12));
  // The interpreter agrees with the compiled tree.
  CHECK(Near(Interpret(*ParseFieldYaml(predictive), {0, 0}, scene.ctx), v, 1e-12));
  // Sooner is stronger: the same miss half the time away.
  Scene sooner({Moving({150, 10}, {-5, 0})});
  CHECK(FieldOf(predictive).Evaluate({0, 0}, sooner.ctx).y() < v.y());
  // Beyond the horizon, or passing farther than range_m, only the current position counts.
  CHECK(FieldOf("{predict_contacts: {horizon_s: 30, of: " + plain + "}}").Evaluate({0, 0}, scene.ctx) == Vec2(0, 0));
  Scene wide({Moving({300, 200}, {-5, 0})});
  CHECK(FieldOf(predictive).Evaluate({0, 0}, wide.ctx) == Vec2(0, 0));
  // Without the boat's own motion (vfleet-field plot), nothing is predicted.
  scene.ctx.has_own_motion = false;
  CHECK(FieldOf(predictive).Evaluate({0, 0}, scene.ctx) == Vec2(0, 0));
}

TEST_CASE("predict_contacts follows a fleet boat's intent, not its velocity", "[field][encounter]") {
  const std::string predictive = "{predict_contacts: {horizon_s: 60, of: {repel_contacts: {k: 100, range_m: 150}}}}";
  // 212 m off to the north-east, heading north away from own's track: nothing to predict. Its
  // controller has just turned it south, across that track: it will pass 84 m off in 36 s.
  LiveContact turning = Moving({150, 150}, {0, 5});
  Scene by_velocity({turning});
  CHECK(FieldOf(predictive).Evaluate({0, 0}, by_velocity.ctx) == Vec2(0, 0));
  turning.has_intent = true;
  turning.intent = {0, -5};
  Scene by_intent({turning});
  const Vec2 v = FieldOf(predictive).Evaluate({0, 0}, by_intent.ctx);
  CHECK(v.norm() > 0.1);
  // Exactly what a contact already moving that way gives, the interpreter agreeing.
  Scene moving_so({Moving({150, 150}, {0, -5})});
  CHECK(Near(v, FieldOf(predictive).Evaluate({0, 0}, moving_so.ctx), 1e-12));
  CHECK(Near(Interpret(*ParseFieldYaml(predictive), {0, 0}, by_intent.ctx), v, 1e-12));
  // An intent to stop: it is predicted where it is, however fast it still goes.
  LiveContact stopping = Moving({300, 10}, {-5, 0});
  stopping.has_intent = true;
  Scene halted({stopping});
  CHECK(FieldOf(predictive).Evaluate({0, 0}, halted.ctx) == Vec2(0, 0));
}

TEST_CASE("predict_contacts grows a contact's reach by its size, a static one repels once", "[field][encounter]") {
  const std::string plain = "{repel_contacts: {k: 100, range_m: 50}}";
  const std::string predictive = "{predict_contacts: {of: " + plain + "}}";
  Scene big({{Vec2(55, 0), 0.0, Vec2(0, 0), 10.0, false}});
  CHECK(FieldOf(plain).Evaluate({0, 0}, big.ctx) == Vec2(0, 0));        // 55 m: out of range
  const Vec2 v = FieldOf(predictive).Evaluate({0, 0}, big.ctx);         // 55 - 10 m: in range
  CHECK(v.x() == Approx(-100.0 / 45));
  CHECK(v.y() == 0);
}

TEST_CASE("colregs turns the repulsion of a vessel to keep clear of, to starboard", "[field][encounter]") {
  const std::string plain = "{repel_contacts: {k: 100, range_m: 150}}";
  const std::string predictive = "{predict_contacts: {horizon_s: 60, of: " + plain + "}}";
  const std::string rules = "{colregs: {deg: 40, of: " + predictive + "}}";
  const Rotation starboard(40);
  const Vec2 astern(-1, 0);  // own vessel eastbound
  SECTION("head on: turned by deg, away to starboard") {
    Scene scene({Moving({100, 0}, {-2, 0})});
    const Vec2 straight = FieldOf(predictive).Evaluate({0, 0}, scene.ctx);
    const Vec2 turned = FieldOf(rules).Evaluate({0, 0}, scene.ctx);
    CHECK(straight.y() == Approx(0).margin(1e-12));
    CHECK(Near(turned, starboard.Forward(straight), 1e-12));
    CHECK(turned.y() < 0);  // eastbound: starboard is south
  }
  SECTION("crossing from starboard: give way, the push astern turned to starboard") {
    Scene scene({Moving({60, -60}, {0, 2})});
    const LiveContact& c = scene.contacts[0];
    const Vec2 expected = starboard.Forward(RepelNow(c, 100) + Push(scene, c, 100, 60, astern));
    CHECK(Near(FieldOf(rules).Evaluate({0, 0}, scene.ctx), expected));
    CHECK(FieldOf(rules).Evaluate({0, 0}, scene.ctx).y() < 0);
  }
  SECTION("overtaking: keep clear, turned alike") {
    Scene scene({Moving({60, 1}, {0.5, 0})});
    const LiveContact& c = scene.contacts[0];
    CHECK(Near(FieldOf(rules).Evaluate({0, 0}, scene.ctx),
               starboard.Forward(RepelNow(c, 100) + Push(scene, c, 100, 60, astern))));
  }
  SECTION("crossing from port: stand on, the prediction over half the horizon only, unturned") {
    const std::string near_plain = "{repel_contacts: {k: 100, range_m: 100}}";
    const std::string near_predictive = "{predict_contacts: {horizon_s: 60, of: " + near_plain + "}}";
    const std::string near_rules = "{colregs: {deg: 40, of: " + near_predictive + "}}";
    // Closest in 45 s (past half the 60 s horizon), 127 m off now: the stand-on boat holds on.
    Scene far({Moving({90, 90}, {0, -2})});
    CHECK(FieldOf(near_predictive).Evaluate({0, 0}, far.ctx).norm() > 0);
    CHECK(FieldOf(near_rules).Evaluate({0, 0}, far.ctx) == Vec2(0, 0));
    // Closest in 20 s, 10 m ahead of it: the other has not given way; the stand-on boat acts,
    // opening the miss over a 30 s horizon.
    Scene near({Moving({50, 40}, {0, -2})});
    const LiveContact& c = near.contacts[0];
    const Approach a = ClosestApproach({0, 0}, {2, 0}, c.position, c.velocity);
    const Vec2 opening = (Vec2(2, 0) * a.in_s - (c.position + c.velocity * a.in_s)).normalized();
    CHECK(Near(FieldOf(near_rules).Evaluate({0, 0}, near.ctx), RepelNow(c, 100) + Push(near, c, 100, 30, opening)));
  }
  SECTION("an opening contact is not turned") {
    Scene scene({Moving({-20, -20}, {-2, -2})});
    CHECK(Near(FieldOf(rules).Evaluate({0, 0}, scene.ctx), FieldOf(plain).Evaluate({0, 0}, scene.ctx)));
  }
  SECTION("the interpreter agrees") {
    Scene scene({Moving({60, -60}, {0, 2}), Moving({100, 0}, {-2, 0}), Moving({40, 40}, {0, -2})});
    for (const Vec2& p : {Vec2(0, 0), Vec2(10, -5), Vec2(-30, 20)}) {
      CHECK(Near(Interpret(*ParseFieldYaml(rules), p, scene.ctx), FieldOf(rules).Evaluate(p, scene.ctx), 1e-12));
    }
  }
}

TEST_CASE("colregs for a sailboat: bearing away from the wind, rule 12 between sailboats", "[field][encounter]") {
  const std::string rules = "{colregs: {deg: 40, of: {predict_contacts: {of: {repel_contacts: {k: 100, range_m: 150}}}}}}";
  // Own sailboat eastbound, the wind from the south: on its starboard side (starboard tack). A
  // sailboat to leeward (north), also on starboard tack, crosses ahead: own, to windward, keeps
  // clear (rule 12), and bears away from the wind: to port.
  std::vector<LiveContact> contacts{{Vec2(80, 40), 0.0, Vec2(1, -std::sqrt(3.0)), 0.0, true}};
  Scene scene(contacts, {2, 0});
  scene.ctx.own_sailboat = true;
  scene.ctx.has_wind = true;
  scene.ctx.wind_from_rad = DegToRad(-90);
  const Vessel own{Vec2(0, 0), Vec2(2, 0), 0.0, true};
  const Vessel other{contacts[0].position, contacts[0].velocity, DegToRad(-60), true};
  REQUIRE(DutyTowards(own, other, true, DegToRad(-90)) == Duty::kGiveWay);
  const Vec2 expected = Rotation(-40).Forward(RepelNow(contacts[0], 100) + Push(scene, contacts[0], 100, 60, Vec2(-1, 0)));
  const Vec2 v = FieldOf(rules).Evaluate({0, 0}, scene.ctx);
  CHECK(Near(v, expected));
  CHECK(v.y() > 0);  // to port: north, away from the wind
}

}  // namespace
}  // namespace vfleet::field::test
