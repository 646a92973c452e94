#pragma once
// Helpers shared by the field tests: building specs in code, random valid trees, and the
// invariants every field must satisfy (modelled on Ceres's AssertLossFunctionIsValid).

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "common/field/field.hpp"
#include "common/field/spec.hpp"
#include "common/field/yaml_codec.hpp"

namespace vfleet::field::test {

// Parses and compiles a tree written in the text format; fails the test on error.
inline Field FieldOf(const std::string& yaml) {
  Result<FieldSpec> spec = ParseFieldYaml(yaml);
  INFO(yaml);
  if (!spec) FAIL(ToString(spec.errors()));
  Result<Field> f = Compile(*spec);
  if (!f) FAIL(ToString(f.errors()));
  return std::move(f).value();
}

inline Vec2 At(const std::string& yaml, double x, double y) { return FieldOf(yaml).Evaluate({x, y}); }

// A number in full precision for building tree texts.
inline std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Relative-or-absolute closeness for vectors.
inline bool Near(const Vec2& a, const Vec2& b, double tol = 1e-12) {
  return (a - b).norm() <= tol * std::max(1.0, b.norm());
}

// A random valid tree of the given depth limit, with parameters in ranges a mission would use.
class RandomTrees {
 public:
  explicit RandomTrees(unsigned seed) : rng_(seed) {}

  FieldSpec Make(int max_depth) {
    FieldSpec spec;
    Grow(spec, max_depth);
    return spec;
  }

 private:
  double U(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int I(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  std::uint32_t Grow(FieldSpec& spec, int depth) {
    const auto index = static_cast<std::uint32_t>(spec.nodes.size());
    spec.nodes.push_back({});
    const bool atom = depth <= 1 || I(0, 2) == 0;
    NodeParams params;
    std::vector<std::uint32_t> children;
    if (atom) {
      switch (I(0, 7)) {
        case 0: params = AttractCircle{U(0.05, 1.0), U(0.5, 20.0)}; break;
        case 1: params = Circular{}; break;
        case 2: params = AttractLine{}; break;
        case 3: params = GoX{}; break;
        case 4: params = AttractPointLong{}; break;
        case 5: params = AttractPointShort{}; break;
        case 6: params = RepelPoint{}; break;
        default: params = RepelLine{}; break;
      }
    } else {
      const int op = I(0, 5);
      const int n = op == 0 ? I(2, 3) : 1;
      switch (op) {
        case 0: params = Add{}; break;
        case 1: params = Rotate{U(-180, 180)}; break;
        case 2: params = Scale{U(0.2, 5.0)}; break;
        case 3: params = Gain{U(-3, 3)}; break;
        case 4: params = Shift{U(-10, 10), U(-10, 10)}; break;
        default: params = Project{U(-180, 180), U(20, 70)}; break;
      }
      for (int i = 0; i < n; ++i) children.push_back(Grow(spec, depth - 1));
    }
    spec.nodes[index] = SpecNode{params, children};
    return index;
  }

  std::mt19937 rng_;
};

// Every field: finite on a grid that crosses its singular points, and the same answer twice.
inline void CheckFieldInvariants(const Field& f) {
  for (double x = -3.0; x <= 3.0; x += 0.5) {
    for (double y = -3.0; y <= 3.0; y += 0.5) {
      const Vec2 v = f.Evaluate({x, y});
      INFO("at (" << x << ", " << y << ")");
      REQUIRE(v.allFinite());
      REQUIRE(v == f.Evaluate({x, y}));
    }
  }
  for (double tiny : {0.0, 1e-300, 1e-12, -1e-12, 1e-9}) {
    REQUIRE(f.Evaluate({tiny, 0.0}).allFinite());
    REQUIRE(f.Evaluate({0.0, tiny}).allFinite());
    REQUIRE(f.Evaluate({tiny, tiny}).allFinite());
  }
}

}  // namespace vfleet::field::test
