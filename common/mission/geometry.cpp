#include "common/mission/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vfleet::mission {

Polygon PolygonOf(const std::vector<Point2>& vertices) {
  Polygon poly;
  poly.reserve(vertices.size());
  for (const auto& v : vertices) poly.emplace_back(v.x, v.y);
  return poly;
}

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

namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Segments ab and cd cross at a point inside both (touching at an end or overlapping along a
// line is not crossing).
bool Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double c1 = Cross(a, b, c), c2 = Cross(a, b, d), c3 = Cross(c, d, a), c4 = Cross(c, d, b);
  return ((c1 > 0 && c2 < 0) || (c1 < 0 && c2 > 0)) && ((c3 > 0 && c4 < 0) || (c3 < 0 && c4 > 0));
}

std::string Vertex(const Polygon& poly, std::size_t i) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%zu] (%g, %g)", i, poly[i].x(), poly[i].y());
  return buf;
}

}  // namespace

std::optional<std::string> PolygonFault(const Polygon& poly) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    // Against every later edge but its neighbours (which share a vertex with it).
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (Cross(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n])) {
        return "its edges cross: " + Vertex(poly, i) + " to " + Vertex(poly, (i + 1) % n) + " and " + Vertex(poly, j) +
               " to " + Vertex(poly, (j + 1) % n) + " (a polygon must not cross itself)";
      }
    }
  }
  // Twice the signed area (shoelace), against the rounding of the coordinates.
  double twice_area = 0, scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % n];
    twice_area += a.x() * b.y() - b.x() * a.y();
    scale = std::max(scale, a.cwiseAbs().maxCoeff());
  }
  if (!(std::abs(twice_area) > 1e-12 * std::max(scale * scale, 1.0))) {
    return "encloses no area: its vertices are on one line";
  }
  return std::nullopt;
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
