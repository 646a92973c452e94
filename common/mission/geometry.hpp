#pragma once
// Plane geometry for mission conditions: polygons in the local frame, closest approaches.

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

// Where two vessels holding their velocities come closest: in `in_s` seconds from now (0 when
// they are already drawing apart, or move alike), at `distance_m` apart.
struct Approach {
  double in_s = 0;
  double distance_m = 0;
};
Approach ClosestApproach(const Eigen::Vector2d& own_position, const Eigen::Vector2d& own_velocity,
                         const Eigen::Vector2d& other_position, const Eigen::Vector2d& other_velocity) noexcept;

}  // namespace vfleet::mission
