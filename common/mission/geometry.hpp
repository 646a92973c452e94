#pragma once
// Plane geometry for mission conditions: polygons in the local frame, closest approaches.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/field/encounter.hpp"
#include "common/mission/mission_spec.hpp"

namespace vfleet::mission {

using Polygon = std::vector<Eigen::Vector2d>;

// A mission's polygon (its vertices as written) as the geometry takes it.
Polygon PolygonOf(const std::vector<Point2>& vertices);

// Even-odd rule; points on an edge may go either way.
bool Inside(const Polygon& polygon, const Eigen::Vector2d& p) noexcept;

// What makes a polygon unfit to bound an area, or nothing: edges that cross (a bow tie, whose
// inside the even-odd rule halves), or vertices on one line (no inside at all). Said with the
// vertices' indices, for the message of whoever read it.
std::optional<std::string> PolygonFault(const Polygon& polygon);

// Distance from p to the polygon's boundary.
double DistanceToBoundary(const Polygon& polygon, const Eigen::Vector2d& p) noexcept;

// How far outside the polygon p is: 0 inside, the distance to the boundary outside.
inline double DistanceOutside(const Polygon& polygon, const Eigen::Vector2d& p) noexcept {
  return Inside(polygon, p) ? 0.0 : DistanceToBoundary(polygon, p);
}

// Where two vessels holding their velocities come closest: in `in_s` seconds from now (0 when
// they are already drawing apart, or move alike), at `distance_m` apart. One computation for
// the `cpa` condition and the predictive fields.
using field::Approach;
using field::ClosestApproach;

}  // namespace vfleet::mission
