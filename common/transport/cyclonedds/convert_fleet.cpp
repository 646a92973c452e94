#include "common/transport/cyclonedds/convert_fleet.hpp"

#include "common/transport/cyclonedds/wire_bounds.hpp"
#include "common/transport/wire_support/member_count.hpp"

namespace vfleet::transport::cyclonedds {
namespace {

// The contract this file converts: the shape of the messages, and the IDL bounds and enumerators
// that must equal messages.hpp's.
VFLEET_ASSERT_MEMBERS(msgs::BoatStatus, 24);
VFLEET_ASSERT_MEMBERS(msgs::Heartbeat, 3);
VFLEET_ASSERT_WIRE_STRING(BoatStatus, failsafe_name, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(BoatStatus, dead_end, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Heartbeat, source, msgs::kMaxIdLength);
VFLEET_ASSERT_MEMBERS(msgs::FleetCommand, 4);
VFLEET_ASSERT_MEMBERS(msgs::Event, 8);
VFLEET_ASSERT_WIRE_STRING(BoatStatus, vehicle_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(BoatStatus, mission_name, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(BoatStatus, phase_name, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(BoatStatus, nearest_contact, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(BoatStatus, rejection, msgs::kMaxTextLength);
VFLEET_ASSERT_WIRE_STRING(FleetCommand, target, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(FleetCommand, argument, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Event, source, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Event, subject, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Event, other, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Event, detail, msgs::kMaxTextLength);
static_assert(static_cast<std::uint32_t>(msgs::BoatMode::kAborted) == vfleet_wire_BOAT_ABORTED);
static_assert(static_cast<std::uint32_t>(msgs::FleetCommandKind::kOperator) == vfleet_wire_FLEET_OPERATOR);
static_assert(static_cast<std::uint32_t>(msgs::kLastEventKind) == vfleet_wire_EVENT_DEAD_END);
static_assert(msgs::kMaxTextLength == vfleet_wire_MAX_TEXT);

void PutNumber(double in, double& out, WireArena& /*arena*/, const FieldPath& /*path*/, Errors& /*errors*/) { out = in; }
void GetNumber(double in, double& out, const FieldPath& /*path*/, Errors& /*errors*/) { out = in; }

void PutStatus(const msgs::BoatStatus& in, vfleet_wire_BoatStatus& out, WireArena& arena, const FieldPath& path,
               Errors& errors) {
  PutString(in.vehicle_id, out.vehicle_id, path.Field("vehicle_id"), errors);
  out.stamp_ns = in.stamp_ns;
  out.mission_revision = in.mission_revision;
  PutString(in.mission_name, out.mission_name, path.Field("mission_name"), errors);
  PutString(in.phase, out.phase_name, path.Field("phase"), errors);
  ConvertEnum(in.mode, msgs::BoatMode::kAborted, out.mode, path.Field("mode"), errors);
  out.desired_heading_rad = in.desired_heading_rad;
  out.field_x = in.field_x;
  out.field_y = in.field_y;
  PutString(in.nearest_contact, out.nearest_contact, path.Field("nearest_contact"), errors);
  out.nearest_contact_m = in.nearest_contact_m;
  out.rejected_revision = in.rejected_revision;
  PutString(in.rejection, out.rejection, path.Field("rejection"), errors);
  out.instance = in.instance;
  out.id_claimed = in.id_claimed;
  out.mission_digest = in.mission_digest;
  out.phase_index = in.phase_index;
  out.phase_since_ns = in.phase_since_ns;
  PutSequence(in.bound, msgs::kMaxBindings, "values", out.bound, arena, path.Field("bound"), errors, PutNumber);
  out.motor_stopped = in.motor_stopped;
  PutString(in.failsafe, out.failsafe_name, path.Field("failsafe"), errors);
  out.failsafe_since_ns = in.failsafe_since_ns;
  out.command_sequence = in.command_sequence;
  PutString(in.dead_end, out.dead_end, path.Field("dead_end"), errors);
}

void GetStatus(const vfleet_wire_BoatStatus& in, msgs::BoatStatus& out, const FieldPath& path, Errors& errors) {
  out.vehicle_id = GetString(in.vehicle_id);
  out.stamp_ns = in.stamp_ns;
  out.mission_revision = in.mission_revision;
  out.mission_name = GetString(in.mission_name);
  out.phase = GetString(in.phase_name);
  ConvertEnum(in.mode, vfleet_wire_BOAT_ABORTED, out.mode, path.Field("mode"), errors);
  out.desired_heading_rad = in.desired_heading_rad;
  out.field_x = in.field_x;
  out.field_y = in.field_y;
  out.nearest_contact = GetString(in.nearest_contact);
  out.nearest_contact_m = in.nearest_contact_m;
  out.rejected_revision = in.rejected_revision;
  out.rejection = GetString(in.rejection);
  out.instance = in.instance;
  out.id_claimed = in.id_claimed;
  out.mission_digest = in.mission_digest;
  out.phase_index = in.phase_index;
  out.phase_since_ns = in.phase_since_ns;
  GetSequence(in.bound, msgs::kMaxBindings, "values", out.bound, path.Field("bound"), errors, GetNumber);
  out.motor_stopped = in.motor_stopped;
  out.failsafe = GetString(in.failsafe_name);
  out.failsafe_since_ns = in.failsafe_since_ns;
  out.command_sequence = in.command_sequence;
  out.dead_end = GetString(in.dead_end);
}

void PutHeartbeat(const msgs::Heartbeat& in, vfleet_wire_Heartbeat& out, WireArena& /*arena*/, const FieldPath& path,
                  Errors& errors) {
  PutString(in.source, out.source, path.Field("source"), errors);
  out.sequence_number = in.sequence;
  out.wall_ns = in.wall_ns;
}

void GetHeartbeat(const vfleet_wire_Heartbeat& in, msgs::Heartbeat& out, const FieldPath& /*path*/, Errors& /*errors*/) {
  out.source = GetString(in.source);
  out.sequence = in.sequence_number;
  out.wall_ns = in.wall_ns;
}

void PutCommand(const msgs::FleetCommand& in, vfleet_wire_FleetCommand& out, WireArena& /*arena*/,
                const FieldPath& path, Errors& errors) {
  PutString(in.target, out.target, path.Field("target"), errors);
  out.sequence_number = in.sequence;
  ConvertEnum(in.kind, msgs::FleetCommandKind::kOperator, out.kind, path.Field("kind"), errors);
  PutString(in.argument, out.argument, path.Field("argument"), errors);
}

void GetCommand(const vfleet_wire_FleetCommand& in, msgs::FleetCommand& out, const FieldPath& path, Errors& errors) {
  out.target = GetString(in.target);
  out.sequence = in.sequence_number;
  ConvertEnum(in.kind, vfleet_wire_FLEET_OPERATOR, out.kind, path.Field("kind"), errors);
  out.argument = GetString(in.argument);
}

void PutEvent(const msgs::Event& in, vfleet_wire_Event& out, WireArena& /*arena*/, const FieldPath& path,
              Errors& errors) {
  out.stamp_ns = in.stamp_ns;
  ConvertEnum(in.kind, msgs::kLastEventKind, out.kind, path.Field("kind"), errors);
  PutString(in.source, out.source, path.Field("source"), errors);
  PutString(in.subject, out.subject, path.Field("subject"), errors);
  PutString(in.other, out.other, path.Field("other"), errors);
  PutString(in.detail, out.detail, path.Field("detail"), errors);
  out.x_m = in.x_m;
  out.y_m = in.y_m;
}

void GetEvent(const vfleet_wire_Event& in, msgs::Event& out, const FieldPath& path, Errors& errors) {
  out.stamp_ns = in.stamp_ns;
  ConvertEnum(in.kind, vfleet_wire_EVENT_DEAD_END, out.kind, path.Field("kind"), errors);
  out.source = GetString(in.source);
  out.subject = GetString(in.subject);
  out.other = GetString(in.other);
  out.detail = GetString(in.detail);
  out.x_m = in.x_m;
  out.y_m = in.y_m;
}

}  // namespace

Errors ToWire(const msgs::BoatStatus& in, vfleet_wire_BoatStatus& out, WireArena& arena) {
  return PutMessage(in, "BoatStatus", out, arena, PutStatus);
}
Result<msgs::BoatStatus> FromWire(const vfleet_wire_BoatStatus& in) {
  return ConvertMessage<msgs::BoatStatus>(in, "BoatStatus", GetStatus);
}
Errors ToWire(const msgs::FleetCommand& in, vfleet_wire_FleetCommand& out, WireArena& arena) {
  return PutMessage(in, "FleetCommand", out, arena, PutCommand);
}
Result<msgs::FleetCommand> FromWire(const vfleet_wire_FleetCommand& in) {
  return ConvertMessage<msgs::FleetCommand>(in, "FleetCommand", GetCommand);
}
Errors ToWire(const msgs::Event& in, vfleet_wire_Event& out, WireArena& arena) {
  return PutMessage(in, "Event", out, arena, PutEvent);
}
Result<msgs::Event> FromWire(const vfleet_wire_Event& in) { return ConvertMessage<msgs::Event>(in, "Event", GetEvent); }

Errors ToWire(const msgs::Heartbeat& in, vfleet_wire_Heartbeat& out, WireArena& arena) {
  return PutMessage(in, "Heartbeat", out, arena, PutHeartbeat);
}
Result<msgs::Heartbeat> FromWire(const vfleet_wire_Heartbeat& in) {
  return ConvertMessage<msgs::Heartbeat>(in, "Heartbeat", GetHeartbeat);
}

}  // namespace vfleet::transport::cyclonedds
