#pragma once
// A field tree's node to and from the wire's FieldNode (kind index, parameters a and b, child
// indices), for either backend. Whether the nodes make a valid tree is the mission's checks'
// business (common/mission/validate_mission.hpp, on the boat); the transport refuses only what
// no FieldSpec can hold: a kind index past the last kind, a child index past the wire's bound.

#include <cstdint>

#include "common/core/error.hpp"
#include "common/field/kinds.hpp"
#include "common/field/spec.hpp"
#include "common/msgs/messages.hpp"
#include "common/transport/wire_support/field_path.hpp"

namespace vfleet::transport {

struct WireNodeParams {
  std::uint8_t kind = 0;
  double a = 0, b = 0;
};

inline WireNodeParams WireParamsOf(const field::SpecNode& node) {
  return {static_cast<std::uint8_t>(node.params.index()), field::GetParam(node.params, 0),
          field::GetParam(node.params, 1)};
}

// The node's kind and parameters (parameters the kind does not have are ignored).
inline bool NodeParamsFromWire(const WireNodeParams& wire, field::NodeParams& out, const FieldPath& path,
                               Errors& errors) {
  auto params = field::NodeParamsForIndex(wire.kind);
  if (!params) {
    errors.push_back({path.Field("kind").ToString(), "unknown field node kind " + std::to_string(wire.kind) +
                                                         " (0.." + std::to_string(field::kKindCount - 1) + ")"});
    return false;
  }
  field::SetParam(*params, 0, wire.a);
  field::SetParam(*params, 1, wire.b);
  out = *params;
  return true;
}

// True if the child index fits the wire's 16-bit node numbers within the node bound.
inline bool CheckChildIndex(std::uint32_t child, const FieldPath& path, Errors& errors) {
  if (child < msgs::kMaxFieldNodes) return true;
  errors.push_back({path.ToString(), "node index " + std::to_string(child) + " exceeds the wire's node bound of " +
                                         std::to_string(msgs::kMaxFieldNodes)});
  return false;
}

}  // namespace vfleet::transport
