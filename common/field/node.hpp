#pragma once
// The runtime form of a field: an immutable tree of nodes behind one tiny const interface, shared
// by atoms and operations. Nodes are made only by Compile() (common/field/field.hpp).

#include <cstddef>
#include <memory>

#include "common/field/vec2.hpp"

namespace vfleet::field {

// A contact as a live node sees it: where it is now, in the tree's frame, and how far it may
// be from there (a report carried on along its course for a while: the uncertainty grows with
// its age). A live node treats it as that much closer. The predictive nodes also read how it
// moves, how big it is and whether it sails.
struct LiveContact {
  Vec2 position = Vec2::Zero();
  double uncertainty_m = 0.0;
  Vec2 velocity = Vec2::Zero();
  double radius_m = 0.0;
  bool sailboat = false;
  // A fleet boat's intended velocity (what its controller steered for at the step before):
  // the predictions follow it, so a peer's turn is seen when it is decided, not once it shows.
  bool has_intent = false;
  Vec2 intent = Vec2::Zero();
};

// The velocity a contact is predicted along: its intent if it has one, else how it moves.
inline const Vec2& Ahead(const LiveContact& c) noexcept { return c.has_intent ? c.intent : c.velocity; }

// Run-time data that live nodes read at evaluation: the boat's current contacts, the measured
// wind and the boat's own motion. Views only (the caller owns the data), so evaluation never
// allocates. The last two members are set by operations on the way down the tree
// (predict_contacts, colregs), never by the caller.
struct EvalContext {
  const LiveContact* contacts = nullptr;
  std::size_t contact_count = 0;
  bool has_wind = false;
  double wind_from_rad = 0.0;  // direction the wind blows from, CCW from east
  bool has_own_motion = false;
  Vec2 own_velocity = Vec2::Zero();
  double own_heading_rad = 0.0;
  bool own_sailboat = false;

  double horizon_s = 0.0;      // > 0 under predict_contacts: contacts also repel where they will pass
  double give_way_deg = 0.0;   // > 0 under colregs: the repulsion rotated by the passing rules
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
