#pragma once
// Mission: phases of field trees with their transitions and bindings (shore -> boat).

#include "common/core/error.hpp"
#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "common/transport/cyclonedds/wire_arena.hpp"
#include "vfleet_wire_c/vfleet.h"

namespace vfleet::transport::cyclonedds {

// ToWire fills `out` (pointing into `arena`: every nested sequence too) and returns every
// problem; empty: ready to write.
Errors ToWire(const msgs::Mission& in, vfleet_wire_Mission& out, WireArena& arena);
Result<msgs::Mission> FromWire(const vfleet_wire_Mission& in);

}  // namespace vfleet::transport::cyclonedds
