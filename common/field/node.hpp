#pragma once
// The runtime form of a field: an immutable tree of nodes behind one tiny const interface, shared
// by atoms and operations. Nodes are made only by Compile() (common/field/field.hpp).

#include <memory>

#include "common/field/vec2.hpp"

namespace vfleet::field {

// Run-time data that live nodes read at evaluation (none yet: the fleet adds contacts and the
// measured wind). Passed by reference so that evaluation never allocates.
struct EvalContext {};

class Node {
 public:
  virtual ~Node() = default;
  Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // The field's vector at p (metres, canonical frame of the tree). Always finite for finite p and
  // valid parameters.
  virtual Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept = 0;
};

using NodePtr = std::unique_ptr<const Node>;

}  // namespace vfleet::field
