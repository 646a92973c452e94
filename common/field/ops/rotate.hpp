#pragma once
#include <cmath>

#include "common/core/angles.hpp"
#include "common/field/node.hpp"

namespace vfleet::field {

// f'(p) = R(a) f(R(-a) p): the child's whole picture turned by a about the origin.
struct Rotation {
  double c, s;
  explicit Rotation(double deg) noexcept : c(std::cos(DegToRad(deg))), s(std::sin(DegToRad(deg))) {}
  Vec2 Forward(const Vec2& v) const noexcept { return {c * v.x() - s * v.y(), s * v.x() + c * v.y()}; }
  Vec2 Inverse(const Vec2& v) const noexcept { return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()}; }
};

class RotateNode final : public Node {
 public:
  RotateNode(double deg, NodePtr child) : rotation_(deg), child_(std::move(child)) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept override {
    return rotation_.Forward(child_->Evaluate(rotation_.Inverse(p), ctx));
  }

 private:
  Rotation rotation_;
  NodePtr child_;
};

}  // namespace vfleet::field
