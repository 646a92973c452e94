#pragma once
// BoatStatus, FleetCommand, Heartbeat and Event: the fleet's reporting and command traffic.

#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "vfleet_wire/vfleet.h"

namespace vfleet::transport::fastdds {

Result<wire::BoatStatus> ToWire(const msgs::BoatStatus& in);
Result<msgs::BoatStatus> FromWire(const wire::BoatStatus& in);

Result<wire::FleetCommand> ToWire(const msgs::FleetCommand& in);
Result<msgs::FleetCommand> FromWire(const wire::FleetCommand& in);

Result<wire::Heartbeat> ToWire(const msgs::Heartbeat& in);
Result<msgs::Heartbeat> FromWire(const wire::Heartbeat& in);

Result<wire::Event> ToWire(const msgs::Event& in);
Result<msgs::Event> FromWire(const wire::Event& in);

}  // namespace vfleet::transport::fastdds
