#pragma once
// The scenario's local tangent plane: x east, y north, metres, origin at a geodetic reference.
// The only place where geodetic and local coordinates are converted (GeographicLib's
// LocalCartesian on the WGS-84 ellipsoid, height 0).

#include <memory>

#include <Eigen/Core>

namespace vfleet {

struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

class LocalFrame {
 public:
  explicit LocalFrame(GeoPoint origin);
  ~LocalFrame();
  LocalFrame(const LocalFrame& other);
  LocalFrame& operator=(const LocalFrame& other);

  GeoPoint origin() const noexcept { return origin_; }
  Eigen::Vector2d ToLocal(GeoPoint p) const;  // east, north in metres
  // The point of the sea surface whose ToLocal is local_m (inverse to well below a micrometre).
  GeoPoint ToGeo(const Eigen::Vector2d& local_m) const;

 private:
  struct Impl;
  GeoPoint origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vfleet
