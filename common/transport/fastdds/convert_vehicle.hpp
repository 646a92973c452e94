#pragma once
// VehicleState and ActuatorCommand: the lock-step pair of the control loop.

#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "vfleet_wire/vfleet.h"

namespace vfleet::transport::fastdds {

Result<wire::VehicleState> ToWire(const msgs::VehicleState& in);
Result<msgs::VehicleState> FromWire(const wire::VehicleState& in);

Result<wire::FleetState> ToWire(const msgs::FleetState& in);
Result<msgs::FleetState> FromWire(const wire::FleetState& in);

Result<wire::ActuatorCommand> ToWire(const msgs::ActuatorCommand& in);
Result<msgs::ActuatorCommand> FromWire(const wire::ActuatorCommand& in);

}  // namespace vfleet::transport::fastdds
