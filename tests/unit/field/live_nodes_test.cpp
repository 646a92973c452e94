// Live nodes: repel_contacts and project_wind read the boat's contacts and measured wind.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "common/core/angles.hpp"
#include "tests/unit/field/field_test_support.hpp"

namespace vfleet::field::test {
namespace {

TEST_CASE("repel_contacts is a shifted, enlarged repel_point per contact in range", "[field][live]") {
  const Field f = FieldOf("{repel_contacts: {k: 50, range_m: 100}}");
  const std::vector<LiveContact> contacts{{Vec2(10, 0)}, {Vec2(-20, 5)}, {Vec2(500, 500)}};
  EvalContext ctx;
  ctx.contacts = contacts.data();
  ctx.contact_count = contacts.size();
  const Field reference = FieldOf(
      "{add: [{shift: {x: 10, y: 0, of: {scale: {k: 50, of: repel_point}}}},"
      "       {shift: {x: -20, y: 5, of: {scale: {k: 50, of: repel_point}}}}]}");
  for (const Vec2& p : {Vec2(0, 0), Vec2(15, 3), Vec2(-30, -30)}) {
    CHECK(Near(f.Evaluate(p, ctx), reference.Evaluate(p), 1e-12));  // (500, 500) is out of range
  }
  CHECK(f.Evaluate({0, 0}) == Vec2(0, 0));  // no contacts, no field
  CHECK(f.Evaluate({10, 0}, ctx).allFinite());  // on top of a contact
}

TEST_CASE("project_wind projects about the measured wind, and passes through without one", "[field][live]") {
  const Field f = FieldOf("{project_wind: {half_angle_deg: 45, of: go_x}}");
  CHECK(f.Evaluate({0, 0}) == Vec2(10, 0));  // no wind measured
  EvalContext ctx;
  ctx.has_wind = true;
  ctx.wind_from_rad = 0.0;  // from the east: go_x points into it
  const Vec2 v = f.Evaluate({0, 0}, ctx);
  CHECK(std::abs(std::atan2(v.y(), v.x())) == Approx(kPi / 4));
  const Field fixed = FieldOf("{project: {wind_from_deg: 0, of: go_x}}");
  CHECK(Near(v, fixed.Evaluate({0, 0}), 1e-12));
  ctx.wind_from_rad = kPi;  // from the west: go_x runs before it, unchanged
  CHECK(f.Evaluate({0, 0}, ctx) == Vec2(10, 0));
}

// A sailboat at the origin beating into a north wind (from +y), heading 10 deg west of it: the
// nearer edge is 45 deg west of the wind (course north-west), the other 45 deg east of it.
EvalContext BeatingNorth(const std::vector<LiveContact>& contacts) {
  EvalContext ctx;
  ctx.has_wind = true;
  ctx.wind_from_rad = kPi / 2;
  ctx.has_own_motion = true;
  ctx.own_velocity = {0.0, 2.0};
  ctx.own_sailboat = true;
  ctx.contacts = contacts.data();
  ctx.contact_count = contacts.size();
  return ctx;
}

double CourseDeg(const Vec2& v) { return RadToDeg(std::atan2(v.y(), v.x())); }

TEST_CASE("project_wind with open_tack_s: the nearer tack while it is clear, as project gives it", "[field][live]") {
  const Field paper = FieldOf("{project_wind: {of: {rotate: {deg: 100, of: go_x}}}}");  // 10 deg west of north
  const Field open = FieldOf("{project_wind: {open_tack_s: 60, of: {rotate: {deg: 100, of: go_x}}}}");
  const std::vector<LiveContact> far{{Vec2(500, -500), 0.0, Vec2(0, 0), 5.0}};
  const EvalContext ctx = BeatingNorth(far);
  CHECK(Near(open.Evaluate({0, 0}, ctx), paper.Evaluate({0, 0}, ctx), 1e-12));
  CHECK(CourseDeg(open.Evaluate({0, 0}, ctx)) == Approx(135.0));  // the nearer edge: north-west
  // Without contacts, or with open_tack_s 0 (the default), exactly the paper's projection.
  const EvalContext alone = BeatingNorth({});
  CHECK(Near(open.Evaluate({0, 0}, alone), paper.Evaluate({0, 0}, alone), 1e-12));
}

TEST_CASE("project_wind with open_tack_s: the other tack when the nearer one runs into a contact", "[field][live]") {
  const Field paper = FieldOf("{project_wind: {of: {rotate: {deg: 100, of: go_x}}}}");
  const Field open = FieldOf("{project_wind: {open_tack_s: 60, of: {rotate: {deg: 100, of: go_x}}}}");
  // A moored vessel 60 m up the north-west tack.
  const std::vector<LiveContact> ahead{{Vec2(-42, 42), 0.0, Vec2(0, 0), 5.0}};
  const EvalContext ctx = BeatingNorth(ahead);
  CHECK(CourseDeg(paper.Evaluate({0, 0}, ctx)) == Approx(135.0));  // the paper sails into it
  const Vec2 v = open.Evaluate({0, 0}, ctx);
  CHECK(CourseDeg(v) == Approx(45.0));  // the north-east tack
  CHECK(v.norm() == Approx(10.0 * std::cos(DegToRad(45.0))));
}

TEST_CASE("project_wind with open_tack_s: bears away when both tacks meet a contact", "[field][live]") {
  const Field open = FieldOf("{project_wind: {open_tack_s: 60, of: {rotate: {deg: 100, of: go_x}}}}");
  // A vessel up each tack: both would be hit, the smaller (north-east) one less deep.
  const std::vector<LiveContact> both{{Vec2(-30, 30), 0.0, Vec2(0, 0), 5.0}, {Vec2(70, 70), 0.0, Vec2(0, 0), 2.0}};
  const Vec2 v = open.Evaluate({0, 0}, BeatingNorth(both));
  CHECK(CourseDeg(v) == Approx(0.0).margin(1e-9));  // a beam reach on the better (north-east) side: east
  CHECK(v.norm() == Approx(10.0));
  // Outside the no-go zone nothing changes, contacts or not.
  const Field reach = FieldOf("{project_wind: {open_tack_s: 60, of: go_x}}");
  CHECK(reach.Evaluate({0, 0}, BeatingNorth(both)) == Vec2(10, 0));
}

TEST_CASE("project_wind's open_tack_s must be finite and >= 0", "[field][live]") {
  // The parser or Compile refuses it, naming the parameter and its range.
  const Result<FieldSpec> spec = ParseFieldYaml("{project_wind: {open_tack_s: -1, of: go_x}}");
  std::string why;
  if (!spec) {
    why = ToString(spec.errors());
  } else {
    const Result<Field> f = Compile(spec.value());
    REQUIRE_FALSE(f);
    why = ToString(f.errors());
  }
  CHECK(why.find("open_tack_s") != std::string::npos);
  CHECK(why.find(">= 0") != std::string::npos);
}

}  // namespace
}  // namespace vfleet::field::test
