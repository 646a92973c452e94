#pragma once
#include "common/field/spec.hpp"
#include "common/field/vec2.hpp"

namespace vfleet::field {

// Paper (4): f(x, y) = (10, 0), a constant field toward +x (east in the canonical frame).
inline Vec2 EvaluateAtom(const GoX&, const Vec2&) noexcept { return {10.0, 0.0}; }

}  // namespace vfleet::field
