#pragma once
#include "common/field/node.hpp"

namespace vfleet::field {

// The paper's "Scalar": f'(p) = f(p / k), the child's picture enlarged k times about the origin
// (vectors keep their magnitudes; a circle of radius r0 becomes one of radius k r0).
class ScaleNode final : public Node {
 public:
  ScaleNode(double k, NodePtr child) : k_(k), child_(std::move(child)) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept override {
    return child_->Evaluate(p / k_, ctx);
  }

 private:
  double k_;
  NodePtr child_;
};

}  // namespace vfleet::field
