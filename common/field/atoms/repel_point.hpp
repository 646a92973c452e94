#pragma once
#include <cmath>

#include "common/field/atoms/singular.hpp"
#include "common/field/spec.hpp"
#include "common/field/vec2.hpp"

namespace vfleet::field {

// Paper (7): f(x, y) = (x, y) / (x^2 + y^2), magnitude 1/r away from the origin.
// Singular at the origin: see singular.hpp.
inline Vec2 EvaluateAtom(const RepelPoint&, const Vec2& p) noexcept {
  const double r2 = p.x() * p.x() + p.y() * p.y();
  if (r2 >= kSingularRadius_m * kSingularRadius_m) return {p.x() / r2, p.y() / r2};
  const double r = std::hypot(p.x(), p.y());
  if (r == 0.0) return {0.0, 0.0};
  // Unit direction first: r may be subnormal, and 1/(r * 1e-9) would overflow.
  return {p.x() / r / kSingularRadius_m, p.y() / r / kSingularRadius_m};
}

}  // namespace vfleet::field
