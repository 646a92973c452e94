#pragma once
#include <cmath>

#include "common/core/angles.hpp"
#include "common/field/node.hpp"

namespace vfleet::field {

// The sailboat's no-go zone: a cone of half angle h centred on the direction the wind blows from.
// A vector strictly inside the cone is replaced by its orthogonal projection onto the nearer
// edge, (v . e) e; a vector on or outside the cone, or zero, passes unchanged. A vector pointing
// exactly into the wind is equally near both edges and goes to the counter-clockwise one.
// With h < 90 degrees the projection keeps a positive magnitude |v| cos(angle to the edge).
struct NoGoCone {
  Vec2 axis;        // unit vector toward the wind's from-direction
  Vec2 ccw_edge;    // axis turned by +h
  Vec2 cw_edge;     // axis turned by -h
  double cos_half;  // cos h

  NoGoCone(double wind_from_deg, double half_angle_deg) noexcept {
    const double a = DegToRad(wind_from_deg);
    const double h = DegToRad(half_angle_deg);
    axis = {std::cos(a), std::sin(a)};
    ccw_edge = {std::cos(a + h), std::sin(a + h)};
    cw_edge = {std::cos(a - h), std::sin(a - h)};
    cos_half = std::cos(h);
  }

  Vec2 Project(const Vec2& v) const noexcept {
    const double norm = v.norm();
    if (norm == 0.0 || v.dot(axis) <= cos_half * norm) return v;  // outside the cone, or on it
    const double on_ccw = v.dot(ccw_edge);
    const double on_cw = v.dot(cw_edge);
    return on_ccw >= on_cw ? Vec2(on_ccw * ccw_edge) : Vec2(on_cw * cw_edge);
  }
};

class ProjectNode final : public Node {
 public:
  ProjectNode(double wind_from_deg, double half_angle_deg, NodePtr child)
      : cone_(wind_from_deg, half_angle_deg), child_(std::move(child)) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept override {
    return cone_.Project(child_->Evaluate(p, ctx));
  }

 private:
  NoGoCone cone_;
  NodePtr child_;
};

}  // namespace vfleet::field
