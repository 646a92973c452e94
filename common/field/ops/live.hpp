#pragma once
// Live nodes: fields made from run-time data (the EvalContext), not from the tree alone.

#include <algorithm>
#include <limits>

#include "common/field/atoms/repel_point.hpp"
#include "common/field/encounter.hpp"
#include "common/field/node.hpp"
#include "common/field/ops/project.hpp"
#include "common/field/ops/rotate.hpp"

namespace vfleet::field {

// One repulsive point at `at`, of uncertainty u, as repel_contacts makes it (below).
inline Vec2 RepelFromPoint(double k, double range_m, const Vec2& p, const Vec2& at, double u) noexcept {
  Vec2 d = p - at;
  if (u > 0.0) {
    const double dist = d.norm();
    if (dist - u > range_m) return Vec2::Zero();
    if (dist > 0.0) d *= std::max(dist - u, 0.01) / dist;
  } else if (d.squaredNorm() > range_m * range_m) {
    return Vec2::Zero();
  }
  return EvaluateAtom(RepelPoint{}, d / k);
}

// One contact's repulsion at p under predict_contacts and colregs (docs/conventions.md, "Live
// nodes"). Its current position repels as under repel_contacts, its reach grown by its size.
// A moving contact that will pass within range_m inside the horizon (own vessel taken at p,
// holding the boat's velocity; the contact along Ahead: a fleet boat's intent, else its
// velocity) also pushes at its closest approach: magnitude
// (1 - t/horizon) k / (miss - u), strongest for a near miss soon, and directed the way that
// opens the miss (from where the contact will be to where own vessel will be). Under colregs,
// a vessel own must keep clear of pushes instead straight back from own's course turned by deg
// to own's give-way side (the paper's rotation of a repulsion ahead), and its current position's
// repulsion is turned alike; one own stands on for is predicted over half the horizon only
// (rule 17: act when the other does not), unturned.
inline Vec2 RepelPredicted(double k, double range_m, const Vec2& p, const LiveContact& c,
                           const EvalContext& ctx) noexcept {
  const double u = c.uncertainty_m + (ctx.horizon_s > 0.0 ? c.radius_m : 0.0);
  const Vec2 now = RepelFromPoint(k, range_m, p, c.position, u);
  const PassingRules rules;
  const Vec2& ahead = Ahead(c);
  if (!ctx.has_own_motion || ahead.norm() < rules.under_way_mps) return now;
  const Vessel own{p, ctx.own_velocity, ctx.own_heading_rad, ctx.own_sailboat};
  const double course = CourseOf(own, rules);
  const Vec2 astern(-std::cos(course), -std::sin(course));
  double horizon = ctx.horizon_s;
  double turn_deg = 0.0;
  if (ctx.give_way_deg > 0.0) {
    const Vessel other{c.position, c.velocity, std::atan2(c.velocity.y(), c.velocity.x()), c.sailboat};
    const Duty duty = DutyTowards(own, other, ctx.has_wind, ctx.wind_from_rad, rules);
    if (duty == Duty::kGiveWay) turn_deg = ctx.give_way_deg * TurnSide(own, ctx.has_wind, ctx.wind_from_rad, rules);
    if (duty == Duty::kStandOn) horizon /= 2.0;
  }
  const Rotation turn(turn_deg);
  Vec2 sum = turn_deg != 0.0 ? turn.Forward(now) : now;
  if (horizon <= 0.0) return sum;
  const Approach a = ClosestApproach(p, ctx.own_velocity, c.position, ahead);
  if (a.in_s <= 0.0 || a.in_s > horizon || a.distance_m - u > range_m) return sum;
  const double magnitude = (1.0 - a.in_s / horizon) * k / std::max(a.distance_m - u, 1.0);
  if (turn_deg != 0.0) return sum + magnitude * turn.Forward(astern);
  const Vec2 opening = (p + ctx.own_velocity * a.in_s) - (c.position + ahead * a.in_s);
  const double n = opening.norm();
  return sum + magnitude * (n > 1e-9 ? Vec2(opening / n) : astern);
}

// Each contact within range_m repels like `scale: {k, of: repel_point}` shifted onto it:
// magnitude k/d. Beyond range_m a contact is ignored (so a far-off ship does not bend the
// track); without contacts the field is zero. A contact of uncertainty u counts as u closer
// (its distance floored at a centimetre): magnitude k/(d - u), in range once d - u <= range_m.
// Under predict_contacts or colregs, each contact as RepelPredicted says.
inline Vec2 RepelFromContacts(double k, double range_m, const Vec2& p, const EvalContext& ctx) noexcept {
  Vec2 sum = Vec2::Zero();
  const bool predictive = ctx.horizon_s > 0.0 || ctx.give_way_deg > 0.0;
  for (std::size_t i = 0; i < ctx.contact_count; ++i) {
    const LiveContact& c = ctx.contacts[i];
    sum += predictive ? RepelPredicted(k, range_m, p, c, ctx) : RepelFromPoint(k, range_m, p, c.position, c.uncertainty_m);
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

// predict_contacts and colregs: the child evaluated with one member of the context set (the
// prediction horizon, the passing rules' turn) for the repel_contacts nodes below.
inline EvalContext With(const EvalContext& ctx, double EvalContext::*member, double value) noexcept {
  EvalContext out = ctx;
  out.*member = value;
  return out;
}

template <double EvalContext::*Member>
class SetContextNode final : public Node {
 public:
  SetContextNode(double value, NodePtr child) : value_(value), child_(std::move(child)) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept override {
    return child_->Evaluate(p, With(ctx, Member, value_));
  }

 private:
  double value_;
  NodePtr child_;
};
using PredictContactsNode = SetContextNode<&EvalContext::horizon_s>;
using ColregsNode = SetContextNode<&EvalContext::give_way_deg>;

// How close a contact comes to own vessel holding `velocity` from p over the next `within_s`
// seconds, less its size and doubt (<= 0: they would meet).
inline double ClosestWithin(const Vec2& p, const Vec2& velocity, const LiveContact& c, double within_s) noexcept {
  const Vec2 r = c.position - p;
  const Vec2 w = Ahead(c) - velocity;
  const double w2 = w.squaredNorm();
  const double t = w2 > 1e-12 ? std::clamp(-r.dot(w) / w2, 0.0, within_s) : 0.0;
  return (r + w * t).norm() - c.radius_m - c.uncertainty_m;
}

// Of the two tacks (the edges of the no-go cone), the one whose course opens the closest approach
// to every contact over within_s, sailed at own speed (at least 0.5 m/s, so that a boat stopped
// head to wind still compares its tacks): the nearer edge, as `project` gives it, unless the
// other opens the miss by more than a metre (no flapping between equal choices) or only the
// other misses; then the other edge, at |v| cos(half angle). When both would meet a contact, a
// beam reach on the better side at |v|: the sailboat bears away, the one way out it has.
inline Vec2 OpenTack(const NoGoCone& cone, const Vec2& v, const Vec2& p, const EvalContext& ctx, double within_s) noexcept {
  const double norm = v.norm();
  if (norm == 0.0 || v.dot(cone.axis) <= cone.cos_half * norm) return v;  // outside the no-go zone
  const bool ccw_nearer = v.dot(cone.ccw_edge) >= v.dot(cone.cw_edge);
  const Vec2& nearer = ccw_nearer ? cone.ccw_edge : cone.cw_edge;
  const Vec2& other = ccw_nearer ? cone.cw_edge : cone.ccw_edge;
  const double speed = std::max(ctx.own_velocity.norm(), 0.5);
  const auto miss = [&](const Vec2& course) {
    double worst = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ctx.contact_count; ++i) {
      worst = std::min(worst, ClosestWithin(p, speed * course, ctx.contacts[i], within_s));
    }
    return worst;
  };
  const double by_nearer = miss(nearer), by_other = miss(other);
  const bool take_other = by_other > by_nearer + 1.0 || (by_nearer <= 0.0 && by_other > 0.0);
  if (by_nearer <= 0.0 && by_other <= 0.0) {
    // Both tacks meet a contact: off the wind, square to it, on the side of the better tack.
    const Vec2& better = take_other ? other : nearer;
    const Vec2 left(-cone.axis.y(), cone.axis.x());
    return norm * (better.dot(left) >= 0.0 ? left : Vec2(-left));
  }
  return take_other ? Vec2(norm * cone.cos_half * other) : cone.Project(v);
}

// The no-go projection about the measured wind; with no wind measured, the child passes
// unchanged (a boat without a wind sensor steers as if there were no no-go zone). With
// open_tack_s > 0 and contacts, the tack is chosen by OpenTack.
inline Vec2 ProjectOnMeasuredWind(double half_angle_deg, double open_tack_s, const Vec2& p, const Vec2& v,
                                  const EvalContext& ctx) noexcept {
  if (!ctx.has_wind) return v;
  const NoGoCone cone(RadToDeg(ctx.wind_from_rad), half_angle_deg);
  if (open_tack_s > 0.0 && ctx.contact_count > 0 && ctx.has_own_motion) return OpenTack(cone, v, p, ctx, open_tack_s);
  return cone.Project(v);
}

class ProjectWindNode final : public Node {
 public:
  ProjectWindNode(double half_angle_deg, double open_tack_s, NodePtr child)
      : half_angle_deg_(half_angle_deg), open_tack_s_(open_tack_s), child_(std::move(child)) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept override {
    return ProjectOnMeasuredWind(half_angle_deg_, open_tack_s_, p, child_->Evaluate(p, ctx), ctx);
  }

 private:
  double half_angle_deg_;
  double open_tack_s_;
  NodePtr child_;
};

}  // namespace vfleet::field
