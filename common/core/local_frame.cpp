#include "common/core/local_frame.hpp"

#include <GeographicLib/LocalCartesian.hpp>

namespace vfleet {

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian lc;
};

LocalFrame::LocalFrame(GeoPoint origin)
    : origin_(origin), impl_(std::make_unique<Impl>(Impl{{origin.lat_deg, origin.lon_deg, 0.0}})) {}
LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& other)
    : origin_(other.origin_), impl_(std::make_unique<Impl>(*other.impl_)) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  origin_ = other.origin_;
  impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

Eigen::Vector2d LocalFrame::ToLocal(GeoPoint p) const {
  double x = 0.0, y = 0.0, z = 0.0;
  impl_->lc.Forward(p.lat_deg, p.lon_deg, 0.0, x, y, z);
  return {x, y};
}

// ToLocal projects a point of the sea surface (height 0) onto the tangent plane and drops the
// third coordinate (the surface's drop below the plane, about d^2 / 2R: 2 cm at 500 m, 8 m at
// 10 km). The inverse must therefore look for the surface point under (x, y), not for the point
// of the plane: taking the plane's point (z = 0) and dropping its height would be off by about
// d h / R (1.3 um at 500 m, 12 mm at 10 km). A few corrections of z converge far below that.
GeoPoint LocalFrame::ToGeo(const Eigen::Vector2d& local_m) const {
  double lat = 0.0, lon = 0.0, h = 0.0, z = 0.0;
  for (int i = 0; i < 3; ++i) {
    impl_->lc.Reverse(local_m.x(), local_m.y(), z, lat, lon, h);
    double x = 0.0, y = 0.0;
    impl_->lc.Forward(lat, lon, 0.0, x, y, z);
  }
  impl_->lc.Reverse(local_m.x(), local_m.y(), z, lat, lon, h);
  return {lat, lon};
}

}  // namespace vfleet
