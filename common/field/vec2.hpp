#pragma once
#include <Eigen/Core>

namespace vfleet::field {
using Vec2 = Eigen::Vector2d;
}  // namespace vfleet::field
