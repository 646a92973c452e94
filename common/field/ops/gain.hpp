#pragma once
#include "common/field/node.hpp"

namespace vfleet::field {

// f'(p) = g f(p): weights a child's magnitude against its siblings (not in the paper).
class GainNode final : public Node {
 public:
  GainNode(double g, NodePtr child) : g_(g), child_(std::move(child)) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept override {
    return g_ * child_->Evaluate(p, ctx);
  }

 private:
  double g_;
  NodePtr child_;
};

}  // namespace vfleet::field
