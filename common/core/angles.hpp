#pragma once
// Angles: radians inside the code, counter-clockwise from east; degrees only at the edges.

#include <cmath>

namespace vfleet {

inline constexpr double kPi = 3.14159265358979323846;

constexpr double DegToRad(double deg) noexcept { return deg * (kPi / 180.0); }
constexpr double RadToDeg(double rad) noexcept { return rad * (180.0 / kPi); }

// Wraps to (-pi, pi].
inline double WrapPi(double a) noexcept {
  double w = std::remainder(a, 2.0 * kPi);  // in [-pi, pi]
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

// Compass degrees (clockwise from north) <-> math radians (counter-clockwise from east).
inline double CompassDegToMathRad(double compass_deg) noexcept {
  return WrapPi(DegToRad(90.0 - compass_deg));
}
inline double MathRadToCompassDeg(double rad) noexcept {
  double c = std::fmod(90.0 - RadToDeg(rad), 360.0);
  return c < 0.0 ? c + 360.0 : c;
}

}  // namespace vfleet
