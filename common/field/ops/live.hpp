#pragma once
// Live nodes: fields made from run-time data (the EvalContext), not from the tree alone.

#include <algorithm>

#include "common/field/atoms/repel_point.hpp"
#include "common/field/node.hpp"
#include "common/field/ops/project.hpp"

namespace vfleet::field {

// Each contact within range_m repels like `scale: {k, of: repel_point}` shifted onto it:
// magnitude k/d. Beyond range_m a contact is ignored (so a far-off ship does not bend the
// track); without contacts the field is zero. A contact of uncertainty u counts as u closer
// (its distance floored at a centimetre): magnitude k/(d - u), in range once d - u <= range_m.
inline Vec2 RepelFromContacts(double k, double range_m, const Vec2& p, const EvalContext& ctx) noexcept {
  Vec2 sum = Vec2::Zero();
  const double range2 = range_m * range_m;
  for (std::size_t i = 0; i < ctx.contact_count; ++i) {
    Vec2 d = p - ctx.contacts[i].position;
    if (const double u = ctx.contacts[i].uncertainty_m; u > 0.0) {
      const double dist = d.norm();
      if (dist - u > range_m) continue;
      if (dist > 0.0) d *= std::max(dist - u, 0.01) / dist;
    } else if (d.squaredNorm() > range2) {
      continue;
    }
    sum += EvaluateAtom(RepelPoint{}, d / k);
  }
  return sum;
}

class RepelContactsNode final : public Node {
 public:
  explicit RepelContactsNode(const RepelContacts& params) : params_(params) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept override {
    return RepelFromContacts(params_.k, params_.range_m, p, ctx);
  }

 private:
  RepelContacts params_;
};

// The no-go projection about the measured wind; with no wind measured, the child passes
// unchanged (a boat without a wind sensor steers as if there were no no-go zone).
inline Vec2 ProjectOnMeasuredWind(double half_angle_deg, const Vec2& v, const EvalContext& ctx) noexcept {
  if (!ctx.has_wind) return v;
  return NoGoCone(RadToDeg(ctx.wind_from_rad), half_angle_deg).Project(v);
}

class ProjectWindNode final : public Node {
 public:
  ProjectWindNode(double half_angle_deg, NodePtr child)
      : half_angle_deg_(half_angle_deg), child_(std::move(child)) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept override {
    return ProjectOnMeasuredWind(half_angle_deg_, child_->Evaluate(p, ctx), ctx);
  }

 private:
  double half_angle_deg_;
  NodePtr child_;
};

}  // namespace vfleet::field
