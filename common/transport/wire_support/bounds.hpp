#pragma once
// The wire's bounds on every message (idl/vfleet.idl), checked on the plain values with no
// generated type in sight: what a backend's ToWire refuses, said the same way ("VehicleState.
// vehicle_id: 12 characters exceed the wire bound of 11"). The in-process bus refuses with it
// what a DDS bus would; the backends' converters make the same checks while they copy, and the
// conversion tests (tests/unit/transport/convert_properties.hpp) hold all three to the same
// answers.

#include "common/core/error.hpp"
#include "common/msgs/messages.hpp"

namespace vfleet::transport {

Errors WireBoundErrors(const msgs::VehicleState& value);
Errors WireBoundErrors(const msgs::FleetState& value);
Errors WireBoundErrors(const msgs::ActuatorCommand& value);
Errors WireBoundErrors(const msgs::SimClock& value);
Errors WireBoundErrors(const msgs::Wind& value);
Errors WireBoundErrors(const msgs::ContactList& value);
Errors WireBoundErrors(const msgs::Mission& value);
Errors WireBoundErrors(const msgs::BoatStatus& value);
Errors WireBoundErrors(const msgs::FleetCommand& value);
Errors WireBoundErrors(const msgs::Heartbeat& value);
Errors WireBoundErrors(const msgs::Event& value);

}  // namespace vfleet::transport
