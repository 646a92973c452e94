// Each operation against its definition (docs/conventions.md), and the algebraic properties
// that follow from those definitions, on random trees.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/field/interpret.hpp"
#include "tests/unit/field/field_test_support.hpp"

namespace vfleet::field::test {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Eigen::Matrix2d R(double deg) {
  Eigen::Matrix2d m;
  m << std::cos(deg * kDeg), -std::sin(deg * kDeg), std::sin(deg * kDeg), std::cos(deg * kDeg);
  return m;
}

// A child with no symmetry, so that a wrong transform shows.
const char* kChild = "{attract_circle: {rho: 0.3, r0: 2}}";
Vec2 Child(const Vec2& p) { return FieldOf(kChild).Evaluate(p); }

std::string Wrap(const std::string& op, const std::string& params) {
  return "{" + op + ": {" + params + (params.empty() ? "" : ", ") + "of: " + kChild + "}}";
}

const Vec2 kSamples[] = {{1, 0}, {0.5, -2}, {-3, 1.5}, {4, 4}, {-0.25, -0.75}};

TEST_CASE("rotate: f'(p) = R(a) f(R(-a) p)", "[field][ops]") {
  for (double deg : {30.0, -75.0, 180.0, 400.0}) {
    const Field f = FieldOf(Wrap("rotate", "deg: " + Num(deg)));
    for (const Vec2& p : kSamples) CHECK(Near(f.Evaluate(p), R(deg) * Child(R(-deg) * p)));
  }
  // go_x turned by 90 degrees points north (counter-clockwise).
  CHECK(Near(At("{rotate: {deg: 90, of: go_x}}", 3, 3), Vec2(0, 10)));
}

TEST_CASE("scale: f'(p) = f(p / k), enlarging the picture k times", "[field][ops]") {
  const Field f = FieldOf(Wrap("scale", "k: 2.5"));
  for (const Vec2& p : kSamples) CHECK(Near(f.Evaluate(p), Child(p / 2.5)));
  // A unit attractive circle scaled by 50 has its zero ring at 50 m.
  const Field ring = FieldOf("{scale: {k: 50, of: {attract_circle: {rho: 1, r0: 1}}}}");
  CHECK(ring.Evaluate({50, 0}).norm() < 1e-12);
  CHECK(ring.Evaluate({40, 0}).x() > 0);
  CHECK(ring.Evaluate({60, 0}).x() < 0);
}

TEST_CASE("gain: f'(p) = g f(p)", "[field][ops]") {
  const Field f = FieldOf(Wrap("gain", "g: -1.5"));
  for (const Vec2& p : kSamples) CHECK(Near(f.Evaluate(p), -1.5 * Child(p)));
}

TEST_CASE("shift: f'(p) = f(p - (x, y)), parameters default to 0", "[field][ops]") {
  const Field f = FieldOf(Wrap("shift", "x: 3, y: -2"));
  for (const Vec2& p : kSamples) CHECK(Near(f.Evaluate(p), Child(p - Vec2(3, -2))));
  const Field only_y = FieldOf(Wrap("shift", "y: 5"));
  for (const Vec2& p : kSamples) CHECK(Near(only_y.Evaluate(p), Child(p - Vec2(0, 5))));
  // A repulsive point shifted onto an obstacle at (10, 20) pushes away from it.
  CHECK(At("{shift: {x: 10, y: 20, of: repel_point}}", 12, 20).x() > 0);
}

TEST_CASE("add: the sum of two or more children, in order", "[field][ops]") {
  const Field f = FieldOf(std::string("{add: [circular, go_x, ") + kChild + "]}");
  for (const Vec2& p : kSamples) CHECK(Near(f.Evaluate(p), Vec2(p.y(), -p.x()) + Vec2(10, 0) + Child(p)));
}

TEST_CASE("project: vectors inside the no-go cone go to its nearer edge, others pass", "[field][ops]") {
  // Wind from the north (90 degrees): the cone is 45..135 degrees.
  // circular is (y, -x), so evaluating it at (-vy, vx) yields exactly the vector (vx, vy).
  const Field cone = FieldOf("{project: {wind_from_deg: 90, of: circular}}");
  const auto project = [&](double vx, double vy) { return cone.Evaluate({-vy, vx}); };
  SECTION("straight into the wind, a tie, goes to the counter-clockwise edge at 135 degrees") {
    const Vec2 v = project(0, 1);
    CHECK(Near(v, Vec2(-0.5, 0.5), 1e-12));
  }
  SECTION("10 degrees right of the wind goes to the 45 degree edge, scaled by cos of the gap") {
    const double a = 80 * kDeg;
    const Vec2 v = project(std::cos(a), std::sin(a));
    const double gap = 35 * kDeg;
    CHECK(Near(v, std::cos(gap) * Vec2(std::cos(45 * kDeg), std::sin(45 * kDeg)), 1e-9));
  }
  SECTION("outside or on the cone, and the zero vector, are unchanged") {
    CHECK(Near(project(1, 0), Vec2(1, 0), 1e-12));
    CHECK(Near(project(0, -1), Vec2(0, -1), 1e-12));
    CHECK(project(0, 0) == Vec2(0, 0));
  }
  SECTION("the half angle is a parameter") {
    const Field narrow = FieldOf("{project: {wind_from_deg: 0, half_angle_deg: 30, of: go_x}}");
    const Vec2 v = narrow.Evaluate({0, 0});  // go_x points straight at a wind from the east
    CHECK(std::atan2(v.y(), v.x()) / kDeg == Approx(30));
  }
}

TEST_CASE("properties of the operations hold on random trees", "[field][ops][properties]") {
  RandomTrees trees(20261213);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-15, 15), angle(-180, 180), factor(0.1, 10);
  for (int t = 0; t < 60; ++t) {
    const std::string tree = PrintFieldYamlFlow(trees.Make(3));
    const Field f = FieldOf(tree);
    const double a = angle(rng), k = factor(rng), x1 = coord(rng), y1 = coord(rng), x2 = coord(rng),
                 y2 = coord(rng);
    const Field rot_back = FieldOf("{rotate: {deg: " + Num(-a) + ", of: {rotate: {deg: " + Num(a) + ", of: " + tree + "}}}}");
    const Field scale_back = FieldOf("{scale: {k: " + Num(1 / k) + ", of: {scale: {k: " + Num(k) + ", of: " + tree + "}}}}");
    const Field two_shifts = FieldOf("{shift: {x: " + Num(x1) + ", y: " + Num(y1) + ", of: {shift: {x: " + Num(x2) +
                                     ", y: " + Num(y2) + ", of: " + tree + "}}}}");
    const Field one_shift = FieldOf("{shift: {x: " + Num(x1 + x2) + ", y: " + Num(y1 + y2) + ", of: " + tree + "}}");
    const Field ab = FieldOf("{add: [" + tree + ", circular]}");
    const Field ba = FieldOf("{add: [circular, " + tree + "]}");
    for (int s = 0; s < 10; ++s) {
      const Vec2 p(coord(rng), coord(rng));
      INFO(tree << " at " << p.transpose());
      // Rounding enters through the transformed point; compare loosely enough for it, tightly
      // enough that a wrong sign or order fails by orders of magnitude.
      CHECK(Near(rot_back.Evaluate(p), f.Evaluate(p), 1e-6));
      CHECK(Near(scale_back.Evaluate(p), f.Evaluate(p), 1e-6));
      CHECK(Near(two_shifts.Evaluate(p), one_shift.Evaluate(p), 1e-6));
      CHECK(Near(ab.Evaluate(p), ba.Evaluate(p), 1e-12));
    }
  }
}

TEST_CASE("project never returns a vector strictly inside the no-go cone", "[field][ops][properties]") {
  RandomTrees trees(99);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-20, 20), angle(-180, 180), half(5, 85);
  for (int t = 0; t < 50; ++t) {
    const double wind = angle(rng), h = half(rng);
    const std::string tree = "{project: {wind_from_deg: " + Num(wind) + ", half_angle_deg: " +
                             Num(h) + ", of: " + PrintFieldYamlFlow(trees.Make(3)) + "}}";
    const Field f = FieldOf(tree);
    const Vec2 axis(std::cos(wind * kDeg), std::sin(wind * kDeg));
    for (int s = 0; s < 40; ++s) {
      const Vec2 v = f.Evaluate({coord(rng), coord(rng)});
      if (v.norm() == 0.0) continue;
      const double off_axis_deg = std::acos(std::clamp(v.normalized().dot(axis), -1.0, 1.0)) / kDeg;
      INFO(tree << " gives " << v.transpose());
      CHECK(off_axis_deg >= h - 1e-6);
    }
  }
}

TEST_CASE("compiled trees agree with the direct interpretation of their spec", "[field][compile]") {
  RandomTrees trees(4242);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-30, 30);
  for (int t = 0; t < 200; ++t) {
    const FieldSpec spec = trees.Make(4);
    const Result<Field> f = Compile(spec);
    REQUIRE(f.ok());
    CheckFieldInvariants(*f);
    for (int s = 0; s < 20; ++s) {
      const Vec2 p(coord(rng), coord(rng));
      CHECK(Near(f->Evaluate(p), Interpret(spec, p), 1e-12));
    }
  }
}

}  // namespace
}  // namespace vfleet::field::test
