#pragma once
#include <vector>

#include "common/field/node.hpp"

namespace vfleet::field {

// Sum of two or more children, as a left fold: ((f0 + f1) + f2) + ...
class AddNode final : public Node {
 public:
  explicit AddNode(std::vector<NodePtr> children) : children_(std::move(children)) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept override {
    Vec2 sum = children_.front()->Evaluate(p, ctx);
    for (std::size_t i = 1; i < children_.size(); ++i) sum += children_[i]->Evaluate(p, ctx);
    return sum;
  }

 private:
  std::vector<NodePtr> children_;
};

}  // namespace vfleet::field
