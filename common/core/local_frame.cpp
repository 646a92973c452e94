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

GeoPoint LocalFrame::ToGeo(const Eigen::Vector2d& local_m) const {
  double lat = 0.0, lon = 0.0, h = 0.0;
  impl_->lc.Reverse(local_m.x(), local_m.y(), 0.0, lat, lon, h);
  return {lat, lon};
}

}  // namespace vfleet
