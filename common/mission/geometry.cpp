#include "common/mission/geometry.hpp"

#include <algorithm>
#include <limits>

namespace vfleet::mission {

bool Inside(const Polygon& poly, const Eigen::Vector2d& p) noexcept {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double DistanceToBoundary(const Polygon& poly, const Eigen::Vector2d& p) noexcept {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d ab = poly[i] - poly[j];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - poly[j]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (poly[j] + t * ab)).norm());
  }
  return best;
}

}  // namespace vfleet::mission
