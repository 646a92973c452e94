#pragma once
// Plane geometry for mission conditions: polygons in the local frame.

#include <vector>

#include <Eigen/Core>

namespace vfleet::mission {

using Polygon = std::vector<Eigen::Vector2d>;

// Even-odd rule; points on an edge may go either way.
bool Inside(const Polygon& polygon, const Eigen::Vector2d& p) noexcept;

// Distance from p to the polygon's boundary.
double DistanceToBoundary(const Polygon& polygon, const Eigen::Vector2d& p) noexcept;

// How far outside the polygon p is: 0 inside, the distance to the boundary outside.
inline double DistanceOutside(const Polygon& polygon, const Eigen::Vector2d& p) noexcept {
  return Inside(polygon, p) ? 0.0 : DistanceToBoundary(polygon, p);
}

}  // namespace vfleet::mission
