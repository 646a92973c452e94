#pragma once
#include <cmath>

#include "common/field/atoms/singular.hpp"
#include "common/field/spec.hpp"
#include "common/field/vec2.hpp"

namespace vfleet::field {

// Paper (8), read as its text says (docs/conventions.md): the x axis repels with magnitude
// 1/distance, f(x, y) = (0, 1/y). Equation (8) as printed, (x, 0)/(x sqrt(x^2+y^2)) = (1/r, 0),
// contradicts that text and is not used. Singular on the line itself: see singular.hpp.
inline Vec2 EvaluateAtom(const RepelLine&, const Vec2& p) noexcept {
  const double y = p.y();
  if (std::abs(y) >= kSingularRadius_m) return {0.0, 1.0 / y};
  if (y == 0.0) return {0.0, 0.0};
  return {0.0, std::copysign(1.0 / kSingularRadius_m, y)};
}

}  // namespace vfleet::field
