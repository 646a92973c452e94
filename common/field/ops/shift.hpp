#pragma once
#include "common/field/node.hpp"

namespace vfleet::field {

// f'(p) = f(p - (x, y)): the child's picture moved so that its origin lies at (x, y).
class ShiftNode final : public Node {
 public:
  ShiftNode(double x, double y, NodePtr child) : offset_(x, y), child_(std::move(child)) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept override {
    return child_->Evaluate(p - offset_, ctx);
  }

 private:
  Vec2 offset_;
  NodePtr child_;
};

}  // namespace vfleet::field
