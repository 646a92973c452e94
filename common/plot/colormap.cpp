#include "common/plot/colormap.hpp"

#include <algorithm>
#include <cmath>

namespace vfleet::plot {

Rgb Ramp(double t) noexcept {
  // Stops read off the viridis ramp at 0, 0.25, 0.5, 0.75, 1; linear in between.
  static constexpr std::array<Rgb, 5> stops{{{0.267, 0.005, 0.329},
                                             {0.229, 0.322, 0.546},
                                             {0.128, 0.567, 0.551},
                                             {0.369, 0.789, 0.383},
                                             {0.993, 0.906, 0.144}}};
  if (!(t > 0.0)) t = 0.0;  // also catches NaN
  t = std::min(t, 1.0);
  const double pos = t * (stops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(pos), stops.size() - 2);
  const double f = pos - static_cast<double>(i);
  const Rgb& a = stops[i];
  const Rgb& b = stops[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

Rgb Palette(std::size_t i) noexcept {
  static constexpr std::array<Rgb, kPaletteSize> colours{{{0.12, 0.47, 0.71},
                                                          {0.84, 0.15, 0.16},
                                                          {0.17, 0.63, 0.17},
                                                          {0.58, 0.40, 0.74},
                                                          {1.00, 0.50, 0.05},
                                                          {0.55, 0.34, 0.29},
                                                          {0.89, 0.47, 0.76},
                                                          {0.09, 0.75, 0.81}}};
  return colours[i % kPaletteSize];
}

}  // namespace vfleet::plot
