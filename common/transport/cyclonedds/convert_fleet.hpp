#pragma once
// BoatStatus, FleetCommand, Heartbeat and Event: the fleet's reporting and command traffic.

#include "common/core/error.hpp"
#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "common/transport/cyclonedds/wire_arena.hpp"
#include "vfleet_wire_c/vfleet.h"

namespace vfleet::transport::cyclonedds {

// ToWire fills `out` (pointing into `arena`) and returns every problem; empty: ready to write.
Errors ToWire(const msgs::BoatStatus& in, vfleet_wire_BoatStatus& out, WireArena& arena);
Result<msgs::BoatStatus> FromWire(const vfleet_wire_BoatStatus& in);

Errors ToWire(const msgs::FleetCommand& in, vfleet_wire_FleetCommand& out, WireArena& arena);
Result<msgs::FleetCommand> FromWire(const vfleet_wire_FleetCommand& in);

Errors ToWire(const msgs::Heartbeat& in, vfleet_wire_Heartbeat& out, WireArena& arena);
Result<msgs::Heartbeat> FromWire(const vfleet_wire_Heartbeat& in);

Errors ToWire(const msgs::Event& in, vfleet_wire_Event& out, WireArena& arena);
Result<msgs::Event> FromWire(const vfleet_wire_Event& in);

}  // namespace vfleet::transport::cyclonedds
