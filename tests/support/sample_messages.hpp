#pragma once
// One distinctive value of every message (every field away from its default, strings and
// sequences of several lengths), and field-by-field equality. Shared by the conversion tests and
// by transport_peer, so that two processes agree on what was sent.

#include <cstddef>
#include <string>

#include "common/msgs/messages.hpp"

namespace vfleet::transport::test {

msgs::VehicleState SampleVehicleState();
// A fleet of `boats` states of both kinds, ids "boat-0", "boat-1", ...
msgs::FleetState SampleFleetState(std::size_t boats);
msgs::ActuatorCommand SampleActuatorCommand();
msgs::Wind SampleWind();
msgs::SimClock SampleSimClock();
msgs::ContactList SampleContactList();
// Large enough (about 100 kB serialized) to be fragmented over UDP.
msgs::Mission SampleMission();
msgs::BoatStatus SampleBoatStatus();
msgs::FleetCommand SampleFleetCommand();
msgs::Heartbeat SampleHeartbeat();
msgs::Event SampleEvent();

bool Same(const msgs::VehicleState& a, const msgs::VehicleState& b);
bool Same(const msgs::FleetState& a, const msgs::FleetState& b);
bool Same(const msgs::ActuatorCommand& a, const msgs::ActuatorCommand& b);
bool Same(const msgs::Wind& a, const msgs::Wind& b);
bool Same(const msgs::SimClock& a, const msgs::SimClock& b);
bool Same(const msgs::ContactList& a, const msgs::ContactList& b);
bool Same(const msgs::Mission& a, const msgs::Mission& b);
bool Same(const msgs::BoatStatus& a, const msgs::BoatStatus& b);
bool Same(const msgs::FleetCommand& a, const msgs::FleetCommand& b);
bool Same(const msgs::Heartbeat& a, const msgs::Heartbeat& b);
bool Same(const msgs::Event& a, const msgs::Event& b);

}  // namespace vfleet::transport::test
