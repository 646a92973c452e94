#pragma once
#include <cmath>

#include "common/field/spec.hpp"
#include "common/field/vec2.hpp"

namespace vfleet::field {

// Paper (3): f(x, y) = (0, (1/y) 10 y atan(-y/50)). The y/y factor is 0/0 on the line; it is
// cancelled, so the field is (0, 10 atan(-y/50)) everywhere and (0, 0) on the line. Its magnitude
// tends to 5 pi (about 15.7) far from the line.
inline Vec2 EvaluateAtom(const AttractLine&, const Vec2& p) noexcept {
  return {0.0, 10.0 * std::atan(-p.y() / 50.0)};
}

}  // namespace vfleet::field
