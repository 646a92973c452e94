// The paper's qualitative claims about its compositions (sections 2.1, 2.2), checked by
// following the field as a boat would: at constant speed along the field's direction.
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/unit/field/field_test_support.hpp"

namespace vfleet::field::test {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Moves at 1 m/s along the field's direction (RK4, 0.1 s steps) and returns the end point.
Vec2 Follow(const Field& f, Vec2 p, double seconds) {
  const double h = 0.1;
  const auto dir = [&](const Vec2& q) {
    const Vec2 v = f.Evaluate(q);
    return v.norm() > 0 ? Vec2(v.normalized()) : Vec2(0, 0);
  };
  for (double t = 0; t < seconds; t += h) {
    const Vec2 k1 = dir(p), k2 = dir(p + h / 2 * k1), k3 = dir(p + h / 2 * k2), k4 = dir(p + h * k3);
    p += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return p;
}

// Circle following (1) + (2), enlarged to a 20 m circle.
const char* kCircle = "{scale: {k: 20, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}";

TEST_CASE("circle following converges to radius r0 from inside and from outside", "[field][paper]") {
  const Field f = FieldOf(kCircle);
  for (const Vec2& start : {Vec2(2, 0), Vec2(0, -10), Vec2(60, 0), Vec2(-100, 100)}) {
    INFO("start " << start.transpose());
    const Vec2 end = Follow(f, start, 600);
    CHECK(end.norm() == Approx(20).margin(0.05));
    // And it keeps circling (clockwise, as (2) turns): the vector is tangent there.
    const Vec2 v = f.Evaluate(end);
    CHECK(std::abs(v.normalized().dot(end.normalized())) < 0.01);
    CHECK((end.x() * v.y() - end.y() * v.x()) < 0);  // clockwise
  }
}

TEST_CASE("line following points toward the line, and along it on the line", "[field][paper]") {
  // Line from A = (10, -20) to B = (110, 80): rotate the canonical x-axis line by 45 degrees and
  // shift it onto A.
  const Vec2 a(10, -20), b(110, 80);
  const Vec2 along = (b - a).normalized(), left(-along.y(), along.x());
  const Field f = FieldOf("{shift: {x: 10, y: -20, of: {rotate: {deg: 45, of: {add: [attract_line, go_x]}}}}}");
  for (double s : {-50.0, 0.0, 30.0, 200.0}) {
    const Vec2 on_line = a + s * along;
    CHECK(f.Evaluate(on_line).normalized().dot(along) == Approx(1.0).epsilon(1e-12));
    for (double d : {-80.0, -5.0, 5.0, 80.0}) {
      const Vec2 v = f.Evaluate(on_line + d * left);
      INFO("s " << s << " d " << d);
      CHECK(v.dot(along) > 0);                     // still going ahead along A -> B
      CHECK(v.dot(left) * d < 0);                  // and toward the line
    }
  }
  const Vec2 end = Follow(f, a + 60 * left, 400);
  CHECK(std::abs((end - a).dot(left)) < 0.05);   // converged onto the line
  CHECK((end - a).dot(along) > 200);             // while making way along it
}

TEST_CASE("the paper's 45 degree maximum inclination is really atan(pi/2) = 57.5 degrees",
          "[field][paper][discrepancy]") {
  // Section 2.1 says attract_line + go_x approaches the line at most at 45 degrees "far away from
  // the line where the vectors of both atomic fields have the same magnitude". With (3) and (4) as
  // printed, |attract_line| tends to 10 pi/2 while |go_x| = 10, so the limit is atan(pi/2).
  const Field f = FieldOf("{add: [attract_line, go_x]}");
  const auto inclination_deg = [&](double y) {
    const Vec2 v = f.Evaluate({0, y});
    return std::atan2(std::abs(v.y()), v.x()) / kDeg;
  };
  CHECK(inclination_deg(-1e9) == Approx(std::atan(3.14159265358979323846 / 2) / kDeg).epsilon(1e-6));
  CHECK(inclination_deg(1e9) == Approx(57.518).margin(1e-3));
  CHECK(inclination_deg(1e9) > 45 + 12);
  // The magnitudes are equal (and the inclination 45 degrees) only at |y| = 50 tan(1) = 77.9 m.
  CHECK(inclination_deg(50 * std::tan(1.0)) == Approx(45).epsilon(1e-9));
  // Inclination grows with distance, as the text says.
  CHECK(inclination_deg(10) < inclination_deg(50));
  CHECK(inclination_deg(50) < inclination_deg(500));
}

TEST_CASE("a repulsive point on the line pushes the follower around it", "[field][paper]") {
  const Field f = FieldOf(
      "{add: [attract_line, go_x, {shift: {x: 100, of: {scale: {k: 200, of: repel_point}}}}]}");
  Vec2 p(0, 2);
  double closest = 1e9;
  for (int i = 0; i < 300; ++i) {
    p = Follow(f, p, 1.0);
    closest = std::min(closest, (p - Vec2(100, 0)).norm());
  }
  CHECK(closest > 5.0);   // went around the obstacle
  CHECK(p.x() > 200);     // and carried on along the line
}

}  // namespace
}  // namespace vfleet::field::test
