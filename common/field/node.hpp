#pragma once
// The runtime form of a field: an immutable tree of nodes behind one tiny const interface, shared
// by atoms and operations. Nodes are made only by Compile() (common/field/field.hpp).

#include <cstddef>
#include <memory>

#include "common/field/vec2.hpp"

namespace vfleet::field {

// A contact as a live node sees it: where it is now, in the tree's frame, and how far it may
// be from there (a report carried on along its course for a while: the uncertainty grows with
// its age). A live node treats it as that much closer.
struct LiveContact {
  Vec2 position = Vec2::Zero();
  double uncertainty_m = 0.0;
};

// Run-time data that live nodes read at evaluation: the boat's current contacts and the
// measured wind. Views only (the caller owns the data), so evaluation never allocates.
struct EvalContext {
  const LiveContact* contacts = nullptr;
  std::size_t contact_count = 0;
  bool has_wind = false;
  double wind_from_rad = 0.0;  // direction the wind blows from, CCW from east
};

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
