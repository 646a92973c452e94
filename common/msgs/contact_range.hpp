#pragma once
// Whether a contact report lies within a range of a point: the one test behind a scenario's
// contact range (ais.range_m). The broadcaster cuts each boat's own list with it (widened by how
// far the boat can have gone), the boat keeps exactly what it passes at the step it answers.
// Written once, so that both sides round alike.

#include "common/msgs/messages.hpp"

namespace vfleet::msgs {

inline bool ReportWithin(const Contact& c, double x_m, double y_m, double range_m) noexcept {
  const double dx = c.x_m - x_m, dy = c.y_m - y_m;
  return dx * dx + dy * dy <= range_m * range_m;
}

}  // namespace vfleet::msgs
