#pragma once
#include <cmath>

#include "common/field/spec.hpp"
#include "common/field/vec2.hpp"

namespace vfleet::field {

// Paper (1): f(x, y) = (x, y) atan(rho (r0 - sqrt(x^2 + y^2))). Points outward inside the circle
// of radius r0 and inward outside it; zero on the circle and at the centre.
inline Vec2 EvaluateAtom(const AttractCircle& a, const Vec2& p) noexcept {
  const double s = std::atan(a.rho * (a.r0 - std::sqrt(p.x() * p.x() + p.y() * p.y())));
  return {p.x() * s, p.y() * s};
}

}  // namespace vfleet::field
