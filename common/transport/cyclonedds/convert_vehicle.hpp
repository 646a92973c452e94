#pragma once
// VehicleState (alone and as a whole FleetState) and ActuatorCommand: the lock-step pair of the
// control loop.

#include "common/core/error.hpp"
#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "common/transport/cyclonedds/wire_arena.hpp"
#include "vfleet_wire_c/vfleet.h"

namespace vfleet::transport::cyclonedds {

// ToWire fills `out` (pointing into `arena`) and returns every problem; empty: ready to write.
Errors ToWire(const msgs::VehicleState& in, vfleet_wire_VehicleState& out, WireArena& arena);
Result<msgs::VehicleState> FromWire(const vfleet_wire_VehicleState& in);

Errors ToWire(const msgs::FleetState& in, vfleet_wire_FleetState& out, WireArena& arena);
Result<msgs::FleetState> FromWire(const vfleet_wire_FleetState& in);

Errors ToWire(const msgs::ActuatorCommand& in, vfleet_wire_ActuatorCommand& out, WireArena& arena);
Result<msgs::ActuatorCommand> FromWire(const vfleet_wire_ActuatorCommand& in);

}  // namespace vfleet::transport::cyclonedds
