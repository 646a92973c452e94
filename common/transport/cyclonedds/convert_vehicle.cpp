#include "common/transport/cyclonedds/convert_vehicle.hpp"

#include "common/transport/cyclonedds/wire_bounds.hpp"
#include "common/transport/wire_support/member_count.hpp"

namespace vfleet::transport::cyclonedds {
namespace {

// The contract this file converts: the shape of the messages, and the IDL bounds and enumerators
// that must equal messages.hpp's.
VFLEET_ASSERT_MEMBERS(msgs::VehicleState, 17);
VFLEET_ASSERT_MEMBERS(msgs::ActuatorCommand, 17);
VFLEET_ASSERT_MEMBERS(msgs::FleetState, 6);
VFLEET_ASSERT_MEMBERS(msgs::ContactSourceStep, 2);
static_assert(msgs::kMaxFleet == vfleet_wire_MAX_FLEET);
static_assert(msgs::kMaxContactSources == vfleet_wire_MAX_CONTACT_SOURCES);
VFLEET_ASSERT_WIRE_STRING(ContactSourceStep, source_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(VehicleState, vehicle_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(ActuatorCommand, vehicle_id, msgs::kMaxIdLength);
static_assert(static_cast<std::uint32_t>(vehicle::kLastVesselKind) == vfleet_wire_VEHICLE_MOTORBOAT);
static_assert(msgs::kMaxIdLength == vfleet_wire_MAX_ID);

// The plain members, the same name and type on both sides: one list serves both directions.
template <typename From, typename To>
void CopyPlainState(const From& in, To& out) {
  out.stamp_ns = in.stamp_ns;
  out.step = in.step;
  out.fleet_count = in.fleet_count;
  out.x_m = in.x_m;
  out.y_m = in.y_m;
  out.heading_rad = in.heading_rad;
  out.surge_mps = in.surge_mps;
  out.sway_mps = in.sway_mps;
  out.yaw_rate_radps = in.yaw_rate_radps;
  out.vx_mps = in.vx_mps;
  out.vy_mps = in.vy_mps;
  out.length_m = in.length_m;
  out.has_intent = in.has_intent;
  out.intent_vx_mps = in.intent_vx_mps;
  out.intent_vy_mps = in.intent_vy_mps;
}

void PutState(const msgs::VehicleState& in, vfleet_wire_VehicleState& out, WireArena& /*arena*/, const FieldPath& path,
              Errors& errors) {
  PutString(in.vehicle_id, out.vehicle_id, path.Field("vehicle_id"), errors);
  ConvertEnum(in.kind, vehicle::kLastVesselKind, out.kind, path.Field("kind"), errors);
  CopyPlainState(in, out);
}

void GetState(const vfleet_wire_VehicleState& in, msgs::VehicleState& out, const FieldPath& path, Errors& errors) {
  out.vehicle_id = GetString(in.vehicle_id);
  ConvertEnum(in.kind, vfleet_wire_VEHICLE_MOTORBOAT, out.kind, path.Field("kind"), errors);
  CopyPlainState(in, out);
}

void PutSource(const msgs::ContactSourceStep& in, vfleet_wire_ContactSourceStep& out, WireArena& /*arena*/,
               const FieldPath& path, Errors& errors) {
  PutString(in.source_id, out.source_id, path.Field("source_id"), errors);
  out.step = in.step;
}

void GetSource(const vfleet_wire_ContactSourceStep& in, msgs::ContactSourceStep& out, const FieldPath& /*path*/,
               Errors& /*errors*/) {
  out.source_id = GetString(in.source_id);
  out.step = in.step;
}

void PutFleet(const msgs::FleetState& in, vfleet_wire_FleetState& out, WireArena& arena, const FieldPath& path,
              Errors& errors) {
  out.stamp_ns = in.stamp_ns;
  out.step = in.step;
  out.has_wind = in.has_wind;
  out.wind_stamp_ns = in.wind_stamp_ns;
  PutSequence(in.states, msgs::kMaxFleet, "states", out.states, arena, path.Field("states"), errors, PutState);
  PutSequence(in.contact_sources, msgs::kMaxContactSources, "contact_sources", out.contact_sources, arena,
              path.Field("contact_sources"), errors, PutSource);
}

void GetFleet(const vfleet_wire_FleetState& in, msgs::FleetState& out, const FieldPath& path, Errors& errors) {
  out.stamp_ns = in.stamp_ns;
  out.step = in.step;
  out.has_wind = in.has_wind;
  out.wind_stamp_ns = in.wind_stamp_ns;
  GetSequence(in.states, msgs::kMaxFleet, "states", out.states, path.Field("states"), errors, GetState);
  GetSequence(in.contact_sources, msgs::kMaxContactSources, "contact_sources", out.contact_sources,
              path.Field("contact_sources"), errors, GetSource);
}

template <typename From, typename To>
void CopyPlainCommand(const From& in, To& out) {
  out.stamp_ns = in.stamp_ns;
  out.step = in.step;
  out.rudder_rad = in.rudder_rad;
  out.sheet_rad = in.sheet_rad;
  out.thrust_n = in.thrust_n;
  out.steering_rad = in.steering_rad;
  out.motor_on = in.motor_on;
  out.answered_x_m = in.answered_x_m;
  out.answered_y_m = in.answered_y_m;
  out.answered_heading_rad = in.answered_heading_rad;
  out.answered_surge_mps = in.answered_surge_mps;
  out.answered_sway_mps = in.answered_sway_mps;
  out.answered_yaw_rate_radps = in.answered_yaw_rate_radps;
  out.has_intent = in.has_intent;
  out.intent_vx_mps = in.intent_vx_mps;
  out.intent_vy_mps = in.intent_vy_mps;
}

void PutCommand(const msgs::ActuatorCommand& in, vfleet_wire_ActuatorCommand& out, WireArena& /*arena*/,
                const FieldPath& path, Errors& errors) {
  PutString(in.vehicle_id, out.vehicle_id, path.Field("vehicle_id"), errors);
  CopyPlainCommand(in, out);
}

void GetCommand(const vfleet_wire_ActuatorCommand& in, msgs::ActuatorCommand& out, const FieldPath& /*path*/,
                Errors& /*errors*/) {
  out.vehicle_id = GetString(in.vehicle_id);
  CopyPlainCommand(in, out);
}

}  // namespace

Errors ToWire(const msgs::FleetState& in, vfleet_wire_FleetState& out, WireArena& arena) {
  return PutMessage(in, "FleetState", out, arena, PutFleet);
}
Result<msgs::FleetState> FromWire(const vfleet_wire_FleetState& in) {
  return ConvertMessage<msgs::FleetState>(in, "FleetState", GetFleet);
}

Errors ToWire(const msgs::VehicleState& in, vfleet_wire_VehicleState& out, WireArena& arena) {
  return PutMessage(in, "VehicleState", out, arena, PutState);
}
Result<msgs::VehicleState> FromWire(const vfleet_wire_VehicleState& in) {
  return ConvertMessage<msgs::VehicleState>(in, "VehicleState", GetState);
}
Errors ToWire(const msgs::ActuatorCommand& in, vfleet_wire_ActuatorCommand& out, WireArena& arena) {
  return PutMessage(in, "ActuatorCommand", out, arena, PutCommand);
}
Result<msgs::ActuatorCommand> FromWire(const vfleet_wire_ActuatorCommand& in) {
  return ConvertMessage<msgs::ActuatorCommand>(in, "ActuatorCommand", GetCommand);
}

}  // namespace vfleet::transport::cyclonedds
