#include "common/transport/fastdds/convert_vehicle.hpp"

#include "common/transport/wire_support/member_count.hpp"
#include "common/transport/fastdds/wire_bounds.hpp"

namespace vfleet::transport::fastdds {
namespace {

// The contract this file converts: the shape of the messages, and the IDL bounds and enumerators
// that must equal messages.hpp's.
VFLEET_ASSERT_MEMBERS(msgs::VehicleState, 17);
VFLEET_ASSERT_MEMBERS(msgs::ActuatorCommand, 17);
VFLEET_ASSERT_MEMBERS(msgs::FleetState, 6);
VFLEET_ASSERT_MEMBERS(msgs::ContactSourceStep, 2);
static_assert(msgs::kMaxFleet == wire::MAX_FLEET);
static_assert(msgs::kMaxContactSources == wire::MAX_CONTACT_SOURCES);
VFLEET_ASSERT_WIRE_STRING(ContactSourceStep, source_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(VehicleState, vehicle_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(ActuatorCommand, vehicle_id, msgs::kMaxIdLength);
static_assert(static_cast<std::uint32_t>(vehicle::kLastVesselKind) == wire::VEHICLE_MOTORBOAT);
static_assert(msgs::kMaxIdLength == wire::MAX_ID);

void PutState(const msgs::VehicleState& in, wire::VehicleState& out, const FieldPath& path, Errors& errors) {
  PutString(in.vehicle_id, out.vehicle_id(), path.Field("vehicle_id"), errors);
  out.stamp_ns(in.stamp_ns);
  out.step(in.step);
  out.fleet_count(in.fleet_count);
  ConvertEnum(in.kind, vehicle::kLastVesselKind, out.kind(), path.Field("kind"), errors);
  out.x_m(in.x_m);
  out.y_m(in.y_m);
  out.heading_rad(in.heading_rad);
  out.surge_mps(in.surge_mps);
  out.sway_mps(in.sway_mps);
  out.yaw_rate_radps(in.yaw_rate_radps);
  out.vx_mps(in.vx_mps);
  out.vy_mps(in.vy_mps);
  out.length_m(in.length_m);
  out.has_intent(in.has_intent);
  out.intent_vx_mps(in.intent_vx_mps);
  out.intent_vy_mps(in.intent_vy_mps);
}

void GetState(const wire::VehicleState& in, msgs::VehicleState& out, const FieldPath& path, Errors& errors) {
  out.vehicle_id = GetString(in.vehicle_id());
  out.stamp_ns = in.stamp_ns();
  out.step = in.step();
  out.fleet_count = in.fleet_count();
  ConvertEnum(in.kind(), wire::VEHICLE_MOTORBOAT, out.kind, path.Field("kind"), errors);
  out.x_m = in.x_m();
  out.y_m = in.y_m();
  out.heading_rad = in.heading_rad();
  out.surge_mps = in.surge_mps();
  out.sway_mps = in.sway_mps();
  out.yaw_rate_radps = in.yaw_rate_radps();
  out.vx_mps = in.vx_mps();
  out.vy_mps = in.vy_mps();
  out.length_m = in.length_m();
  out.has_intent = in.has_intent();
  out.intent_vx_mps = in.intent_vx_mps();
  out.intent_vy_mps = in.intent_vy_mps();
}

void PutSource(const msgs::ContactSourceStep& in, wire::ContactSourceStep& out, const FieldPath& path, Errors& errors) {
  PutString(in.source_id, out.source_id(), path.Field("source_id"), errors);
  out.step(in.step);
}

void GetSource(const wire::ContactSourceStep& in, msgs::ContactSourceStep& out, const FieldPath& /*path*/,
               Errors& /*errors*/) {
  out.source_id = GetString(in.source_id());
  out.step = in.step();
}

void PutFleet(const msgs::FleetState& in, wire::FleetState& out, const FieldPath& path, Errors& errors) {
  out.stamp_ns(in.stamp_ns);
  out.step(in.step);
  out.has_wind(in.has_wind);
  out.wind_stamp_ns(in.wind_stamp_ns);
  ConvertSequence(in.states, msgs::kMaxFleet, "states", out.states(), path.Field("states"), errors, PutState);
  ConvertSequence(in.contact_sources, msgs::kMaxContactSources, "contact_sources", out.contact_sources(),
                  path.Field("contact_sources"), errors, PutSource);
}

void GetFleet(const wire::FleetState& in, msgs::FleetState& out, const FieldPath& path, Errors& errors) {
  out.stamp_ns = in.stamp_ns();
  out.step = in.step();
  out.has_wind = in.has_wind();
  out.wind_stamp_ns = in.wind_stamp_ns();
  ConvertSequence(in.states(), msgs::kMaxFleet, "states", out.states, path.Field("states"), errors, GetState);
  ConvertSequence(in.contact_sources(), msgs::kMaxContactSources, "contact_sources", out.contact_sources,
                  path.Field("contact_sources"), errors, GetSource);
}

void PutCommand(const msgs::ActuatorCommand& in, wire::ActuatorCommand& out, const FieldPath& path,
                Errors& errors) {
  PutString(in.vehicle_id, out.vehicle_id(), path.Field("vehicle_id"), errors);
  out.stamp_ns(in.stamp_ns);
  out.step(in.step);
  out.rudder_rad(in.rudder_rad);
  out.sheet_rad(in.sheet_rad);
  out.thrust_n(in.thrust_n);
  out.steering_rad(in.steering_rad);
  out.motor_on(in.motor_on);
  out.answered_x_m(in.answered_x_m);
  out.answered_y_m(in.answered_y_m);
  out.answered_heading_rad(in.answered_heading_rad);
  out.answered_surge_mps(in.answered_surge_mps);
  out.answered_sway_mps(in.answered_sway_mps);
  out.answered_yaw_rate_radps(in.answered_yaw_rate_radps);
  out.has_intent(in.has_intent);
  out.intent_vx_mps(in.intent_vx_mps);
  out.intent_vy_mps(in.intent_vy_mps);
}

void GetCommand(const wire::ActuatorCommand& in, msgs::ActuatorCommand& out, const FieldPath& /*path*/,
                Errors& /*errors*/) {
  out.vehicle_id = GetString(in.vehicle_id());
  out.stamp_ns = in.stamp_ns();
  out.step = in.step();
  out.rudder_rad = in.rudder_rad();
  out.sheet_rad = in.sheet_rad();
  out.thrust_n = in.thrust_n();
  out.steering_rad = in.steering_rad();
  out.motor_on = in.motor_on();
  out.answered_x_m = in.answered_x_m();
  out.answered_y_m = in.answered_y_m();
  out.answered_heading_rad = in.answered_heading_rad();
  out.answered_surge_mps = in.answered_surge_mps();
  out.answered_sway_mps = in.answered_sway_mps();
  out.answered_yaw_rate_radps = in.answered_yaw_rate_radps();
  out.has_intent = in.has_intent();
  out.intent_vx_mps = in.intent_vx_mps();
  out.intent_vy_mps = in.intent_vy_mps();
}

}  // namespace

Result<wire::FleetState> ToWire(const msgs::FleetState& in) {
  return ConvertMessage<wire::FleetState>(in, "FleetState", PutFleet);
}
Result<msgs::FleetState> FromWire(const wire::FleetState& in) {
  return ConvertMessage<msgs::FleetState>(in, "FleetState", GetFleet);
}

Result<wire::VehicleState> ToWire(const msgs::VehicleState& in) {
  return ConvertMessage<wire::VehicleState>(in, "VehicleState", PutState);
}
Result<msgs::VehicleState> FromWire(const wire::VehicleState& in) {
  return ConvertMessage<msgs::VehicleState>(in, "VehicleState", GetState);
}
Result<wire::ActuatorCommand> ToWire(const msgs::ActuatorCommand& in) {
  return ConvertMessage<wire::ActuatorCommand>(in, "ActuatorCommand", PutCommand);
}
Result<msgs::ActuatorCommand> FromWire(const wire::ActuatorCommand& in) {
  return ConvertMessage<msgs::ActuatorCommand>(in, "ActuatorCommand", GetCommand);
}

}  // namespace vfleet::transport::fastdds
