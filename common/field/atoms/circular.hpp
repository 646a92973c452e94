#pragma once
#include "common/field/spec.hpp"
#include "common/field/vec2.hpp"

namespace vfleet::field {

// Paper (2): f(x, y) = (y, -x), clockwise rotation about the origin.
inline Vec2 EvaluateAtom(const Circular&, const Vec2& p) noexcept { return {p.y(), -p.x()}; }

}  // namespace vfleet::field
