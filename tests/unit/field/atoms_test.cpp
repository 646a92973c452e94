// Each atom against the paper's equation (1)-(8), written out again here from the formulas of
// docs/conventions.md ("Atoms"; the paper's printed forms are in "Discrepancies in the paper").
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/unit/field/field_test_support.hpp"

namespace vfleet::field::test {
namespace {

constexpr double kPiHere = 3.14159265358979323846;
const double kPoints[][2] = {{1, 0}, {0, 1}, {-2, 3}, {3.5, -1.25}, {-40, -70}, {0.3, 0.4}, {100, 1e-3}};

TEST_CASE("attract_circle is equation (1): (x, y) atan(rho (r0 - r))", "[field][atoms]") {
  const double rho = 0.5, r0 = 2.0;
  const Field f = FieldOf("{attract_circle: {rho: 0.5, r0: 2}}");
  for (const auto& p : kPoints) {
    const double x = p[0], y = p[1], r = std::sqrt(x * x + y * y);
    const Vec2 expected(x * std::atan(rho * (r0 - r)), y * std::atan(rho * (r0 - r)));
    CHECK(Near(f.Evaluate({x, y}), expected));
  }
  SECTION("outward inside the circle, inward outside, zero on it and at the centre") {
    CHECK(f.Evaluate({1, 0}).x() > 0);
    CHECK(f.Evaluate({3, 0}).x() < 0);
    CHECK(f.Evaluate({0, 2}).norm() < 1e-15);
    CHECK(f.Evaluate({0, 0}).norm() == 0.0);
  }
}

TEST_CASE("circular is equation (2): (y, -x), turning clockwise", "[field][atoms]") {
  const Field f = FieldOf("circular");
  for (const auto& p : kPoints) CHECK(Near(f.Evaluate({p[0], p[1]}), Vec2(p[1], -p[0])));
  // On the positive y axis the vector points east: clockwise about the origin.
  CHECK(f.Evaluate({0, 1}).x() > 0);
}

TEST_CASE("attract_line is equation (3): (0, (1/y) 10 y atan(-y/50)), zero on the line", "[field][atoms]") {
  const Field f = FieldOf("attract_line");
  for (const auto& p : kPoints) {
    const double y = p[1];
    if (y == 0.0) continue;  // the printed form is 0/0 there; the line itself is checked below
    CHECK(Near(f.Evaluate({p[0], y}), Vec2(0.0, (1.0 / y) * (10.0 * y * std::atan(-y / 50.0))), 1e-14));
  }
  CHECK(f.Evaluate({5, 0}) == Vec2(0, 0));
  CHECK(f.Evaluate({5, 10}).y() < 0);
  CHECK(f.Evaluate({5, -10}).y() > 0);
  // Far away the magnitude tends to 10 * pi/2.
  CHECK(f.Evaluate({0, 1e9}).norm() == Approx(5 * kPiHere).epsilon(1e-6));
}

TEST_CASE("go_x is equation (4): (10, 0) everywhere", "[field][atoms]") {
  const Field f = FieldOf("go_x");
  for (const auto& p : kPoints) CHECK(f.Evaluate({p[0], p[1]}) == Vec2(10, 0));
}

TEST_CASE("attract_point_long is equation (5): magnitude exp(-1/r) toward the point", "[field][atoms]") {
  const Field f = FieldOf("attract_point_long");
  for (const auto& p : kPoints) {
    const double x = p[0], y = p[1], r = std::sqrt(x * x + y * y);
    const Vec2 v = f.Evaluate({x, y});
    CHECK(v.norm() == Approx(std::exp(-1.0 / r)).epsilon(1e-13));
    CHECK(Near(v, -Vec2(x, y) / r * std::exp(-1.0 / r)));
  }
  SECTION("the paper's requirements: constant limit far away, zero at the point") {
    CHECK(f.Evaluate({1e6, 0}).norm() == Approx(1.0).epsilon(1e-5));
    CHECK(f.Evaluate({0, 0}) == Vec2(0, 0));
    CHECK(f.Evaluate({1e-3, 0}).norm() < 1e-300);
  }
}

TEST_CASE("attract_point_short is equation (6): -(x, y)/(x^2 + y^2)", "[field][atoms]") {
  const Field f = FieldOf("attract_point_short");
  for (const auto& p : kPoints) {
    const double x = p[0], y = p[1];
    CHECK(Near(f.Evaluate({x, y}), Vec2(-x, -y) / (x * x + y * y)));
  }
  CHECK(f.Evaluate({0.1, 0}).norm() > f.Evaluate({1, 0}).norm());  // stronger when closer
}

TEST_CASE("repel_point is equation (7): (x, y)/(x^2 + y^2), away from the point", "[field][atoms]") {
  const Field f = FieldOf("repel_point");
  for (const auto& p : kPoints) {
    const double x = p[0], y = p[1];
    CHECK(Near(f.Evaluate({x, y}), Vec2(x, y) / (x * x + y * y)));
  }
  CHECK(f.Evaluate({2, 0}).x() > 0);
  CHECK(f.Evaluate({-2, 0}).x() < 0);
}

TEST_CASE("repel_line is the text of (8): (0, 1/y), not the printed (1/r, 0)", "[field][atoms]") {
  const Field f = FieldOf("repel_line");
  for (const auto& p : kPoints) CHECK(Near(f.Evaluate({p[0], p[1]}), Vec2(0, 1.0 / p[1])));
  // Only the distance to the x axis matters.
  CHECK(f.Evaluate({-50, 2}) == f.Evaluate({50, 2}));
  // The printed equation would give (1/r, 0): a field along the line, which repels nothing.
  const double x = 3, y = 4;
  const Vec2 printed = Vec2(x, 0.0) / (x * std::sqrt(x * x + y * y));
  CHECK(printed.isApprox(Vec2(0.2, 0)));
  CHECK_FALSE(Near(f.Evaluate({x, y}), printed, 1e-3));
}

TEST_CASE("singular points give the documented finite results", "[field][atoms][singular]") {
  SECTION("exactly at the centre: the zero vector") {
    for (const char* atom : {"attract_point_long", "attract_point_short", "repel_point"}) {
      INFO(atom);
      CHECK(At(atom, 0, 0) == Vec2(0, 0));
    }
    CHECK(At("repel_line", 7, 0) == Vec2(0, 0));
  }
  SECTION("closer than 1e-9 m: magnitude held at 1e9, direction kept") {
    const Vec2 v = At("repel_point", 1e-12, 0);
    CHECK(v.x() == Approx(1e9));
    CHECK(v.y() == 0.0);
    const Vec2 w = At("attract_point_short", 0, -1e-200);
    CHECK(w.y() == Approx(1e9));
    const Vec2 l = At("repel_line", 0, -1e-15);
    CHECK(l.y() == Approx(-1e9));
  }
  SECTION("just outside 1e-9 m the equation itself holds, so the result is continuous") {
    CHECK(At("repel_point", 2e-9, 0).x() == Approx(5e8));
    CHECK(At("repel_point", 1e-9 * (1 - 1e-12), 0).x() == Approx(1e9));
  }
}

TEST_CASE("every atom satisfies the field invariants", "[field][atoms]") {
  for (const char* atom : {"{attract_circle: {rho: 1, r0: 1}}", "circular", "attract_line", "go_x",
                           "attract_point_long", "attract_point_short", "repel_point", "repel_line"}) {
    INFO(atom);
    CheckFieldInvariants(FieldOf(atom));
  }
}

}  // namespace
}  // namespace vfleet::field::test
