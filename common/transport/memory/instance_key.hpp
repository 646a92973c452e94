#pragma once
// The instance key of each message type, as idl/vfleet.idl marks it (@key): keep-last history
// is kept per instance. Types without a key have one instance ("").

#include <string>

#include "common/msgs/messages.hpp"

namespace vfleet::transport::memory {

inline const std::string& InstanceKey(const msgs::VehicleState& m) { return m.vehicle_id; }
inline const std::string& InstanceKey(const msgs::ActuatorCommand& m) { return m.vehicle_id; }
inline const std::string& InstanceKey(const msgs::ContactList& m) { return m.source_id; }
inline const std::string& InstanceKey(const msgs::Mission& m) { return m.vehicle_id; }
inline const std::string& InstanceKey(const msgs::BoatStatus& m) { return m.vehicle_id; }
inline const std::string& InstanceKey(const msgs::FleetCommand& m) { return m.target; }
inline const std::string& InstanceKey(const msgs::Heartbeat& m) { return m.source; }
template <typename T>
const std::string& InstanceKey(const T&) {
  static const std::string kSingleInstance;
  return kSingleInstance;
}

}  // namespace vfleet::transport::memory
