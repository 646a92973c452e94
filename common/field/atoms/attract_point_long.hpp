#pragma once
#include <cmath>

#include "common/field/spec.hpp"
#include "common/field/vec2.hpp"

namespace vfleet::field {

// Paper (5): magnitude exp(-1/r), r = sqrt(x^2 + y^2), pointing at the origin:
// f(x, y) = -(x, y)/r exp(-1/r). Magnitude tends to 1 far away and to 0 at the point, where
// the vector is (0, 0) (the limit; exp(-1/r) underflows to 0 well before r does).
inline Vec2 EvaluateAtom(const AttractPointLong&, const Vec2& p) noexcept {
  const double r = std::hypot(p.x(), p.y());
  if (r == 0.0) return {0.0, 0.0};
  const double m = std::exp(-1.0 / r) / r;
  return {-p.x() * m, -p.y() * m};
}

}  // namespace vfleet::field
