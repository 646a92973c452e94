// Live nodes: repel_contacts and project_wind read the boat's contacts and measured wind.
#include <catch2/catch.hpp>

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

}  // namespace
}  // namespace vfleet::field::test
