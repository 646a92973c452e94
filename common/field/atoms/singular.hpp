#pragma once
// The paper's point and line fields (5)-(8) divide by the distance to their centre. Closer than
// kSingularRadius_m, the magnitude is held at its value at that radius (1e9 for (6)-(8)) and the
// direction kept; exactly at the centre, where no direction exists, the vector is zero. So every
// atom is finite everywhere, and a boat never reads NaN from its field.

namespace vfleet::field {

inline constexpr double kSingularRadius_m = 1e-9;

}  // namespace vfleet::field
