#pragma once
// A perceptually ordered colour ramp (dark blue -> teal -> green -> yellow, close to viridis)
// for magnitudes, and a fixed palette for categorical things such as boats.

#include <array>
#include <cstddef>

namespace vfleet::plot {

struct Rgb {
  double r, g, b;
};

// t in [0, 1] (clamped).
Rgb Ramp(double t) noexcept;

// Distinct colours for tracks; cycles after kPaletteSize entries.
inline constexpr std::size_t kPaletteSize = 8;
Rgb Palette(std::size_t i) noexcept;

}  // namespace vfleet::plot
