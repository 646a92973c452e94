#include "common/transport/fastdds/convert_mission.hpp"

#include "common/transport/wire_support/member_count.hpp"
#include "common/transport/fastdds/wire_bounds.hpp"

namespace vfleet::transport::fastdds {
namespace {

// The contract this file converts: the shape of the messages, and the IDL bounds and enumerators
// that must equal messages.hpp's.
VFLEET_ASSERT_MEMBERS(FieldNode, 4);
VFLEET_ASSERT_MEMBERS(FieldTree, 1);
VFLEET_ASSERT_MEMBERS(Point2, 2);
VFLEET_ASSERT_MEMBERS(Transition, 11);
VFLEET_ASSERT_MEMBERS(Binding, 6);
VFLEET_ASSERT_MEMBERS(Phase, 5);
VFLEET_ASSERT_MEMBERS(Mission, 4);
VFLEET_ASSERT_WIRE_STRING(Mission, vehicle_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(Mission, name, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Phase, name, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Transition, contact_id, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Transition, command, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Transition, target_phase, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Binding, name, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Binding, contact_id, msgs::kMaxNameLength);
static_assert(static_cast<std::uint32_t>(msgs::ConditionKind::kOperatorCommand) ==
              wire::CONDITION_OPERATOR_COMMAND);
static_assert(static_cast<std::uint32_t>(msgs::BindingKind::kContactY) == wire::BINDING_CONTACT_Y);
static_assert(msgs::kMaxFieldNodes == wire::MAX_FIELD_NODES);
static_assert(msgs::kMaxNodeChildren == wire::MAX_NODE_CHILDREN);
static_assert(msgs::kMaxPhases == wire::MAX_PHASES);
static_assert(msgs::kMaxTransitions == wire::MAX_TRANSITIONS);
static_assert(msgs::kMaxPolygon == wire::MAX_POLYGON);
static_assert(msgs::kMaxBindings == wire::MAX_BINDINGS);

// Node kinds and child indices are the field library's business (Validate on the boat); the
// transport only enforces the wire bounds.
void PutNode(const msgs::FieldNode& in, wire::FieldNode& out, const FieldPath& path, Errors& errors) {
  out.kind(in.kind);
  out.a(in.a);
  out.b(in.b);
  if (CheckCount(in.children.size(), msgs::kMaxNodeChildren, "children", path.Field("children"), errors)) {
    out.children() = in.children;
  }
}

void GetNode(const wire::FieldNode& in, msgs::FieldNode& out, const FieldPath& path, Errors& errors) {
  out.kind = in.kind();
  out.a = in.a();
  out.b = in.b();
  if (CheckCount(in.children().size(), msgs::kMaxNodeChildren, "children", path.Field("children"), errors)) {
    out.children = in.children();
  }
}

void PutPoint(const msgs::Point2& in, wire::Point2& out, const FieldPath& /*path*/, Errors& /*errors*/) {
  out.x(in.x);
  out.y(in.y);
}

void GetPoint(const wire::Point2& in, msgs::Point2& out, const FieldPath& /*path*/, Errors& /*errors*/) {
  out.x = in.x();
  out.y = in.y();
}

void PutTransition(const msgs::Transition& in, wire::Transition& out, const FieldPath& path, Errors& errors) {
  ConvertEnum(in.condition, msgs::ConditionKind::kOperatorCommand, out.condition(), path.Field("condition"),
              errors);
  out.x(in.x);
  out.y(in.y);
  out.radius_m(in.radius_m);
  out.distance_m(in.distance_m);
  out.seconds(in.seconds);
  ConvertSequence(in.polygon, msgs::kMaxPolygon, "vertices", out.polygon(), path.Field("polygon"), errors,
                  PutPoint);
  PutString(in.contact_id, out.contact_id(), path.Field("contact_id"), errors);
  PutString(in.command, out.command(), path.Field("command"), errors);
  PutString(in.target_phase, out.target_phase(), path.Field("target_phase"), errors);
  out.stop_motor(in.stop_motor);
}

void GetTransition(const wire::Transition& in, msgs::Transition& out, const FieldPath& path, Errors& errors) {
  ConvertEnum(in.condition(), wire::CONDITION_OPERATOR_COMMAND, out.condition, path.Field("condition"),
              errors);
  out.x = in.x();
  out.y = in.y();
  out.radius_m = in.radius_m();
  out.distance_m = in.distance_m();
  out.seconds = in.seconds();
  ConvertSequence(in.polygon(), msgs::kMaxPolygon, "vertices", out.polygon, path.Field("polygon"), errors,
                  GetPoint);
  out.contact_id = GetString(in.contact_id());
  out.command = GetString(in.command());
  out.target_phase = GetString(in.target_phase());
  out.stop_motor = in.stop_motor();
}

void PutBinding(const msgs::Binding& in, wire::Binding& out, const FieldPath& path, Errors& errors) {
  PutString(in.name, out.name(), path.Field("name"), errors);
  ConvertEnum(in.kind, msgs::BindingKind::kContactY, out.kind(), path.Field("kind"), errors);
  PutString(in.contact_id, out.contact_id(), path.Field("contact_id"), errors);
  out.offset_deg(in.offset_deg);
  out.node(in.node);
  out.param(in.param);
}

void GetBinding(const wire::Binding& in, msgs::Binding& out, const FieldPath& path, Errors& errors) {
  out.name = GetString(in.name());
  ConvertEnum(in.kind(), wire::BINDING_CONTACT_Y, out.kind, path.Field("kind"), errors);
  out.contact_id = GetString(in.contact_id());
  out.offset_deg = in.offset_deg();
  out.node = in.node();
  out.param = in.param();
}

void PutPhase(const msgs::Phase& in, wire::Phase& out, const FieldPath& path, Errors& errors) {
  PutString(in.name, out.name(), path.Field("name"), errors);
  const FieldPath field = path.Field("field");
  ConvertSequence(in.field.nodes, msgs::kMaxFieldNodes, "nodes", out.field().nodes(), field.Field("nodes"),
                  errors, PutNode);
  ConvertSequence(in.transitions, msgs::kMaxTransitions, "transitions", out.transitions(),
                  path.Field("transitions"), errors, PutTransition);
  ConvertSequence(in.bindings, msgs::kMaxBindings, "bindings", out.bindings(), path.Field("bindings"), errors,
                  PutBinding);
  out.stop_motor(in.stop_motor);
}

void GetPhase(const wire::Phase& in, msgs::Phase& out, const FieldPath& path, Errors& errors) {
  out.name = GetString(in.name());
  const FieldPath field = path.Field("field");
  ConvertSequence(in.field().nodes(), msgs::kMaxFieldNodes, "nodes", out.field.nodes, field.Field("nodes"),
                  errors, GetNode);
  ConvertSequence(in.transitions(), msgs::kMaxTransitions, "transitions", out.transitions,
                  path.Field("transitions"), errors, GetTransition);
  ConvertSequence(in.bindings(), msgs::kMaxBindings, "bindings", out.bindings, path.Field("bindings"), errors,
                  GetBinding);
  out.stop_motor = in.stop_motor();
}

void PutMission(const msgs::Mission& in, wire::Mission& out, const FieldPath& path, Errors& errors) {
  PutString(in.vehicle_id, out.vehicle_id(), path.Field("vehicle_id"), errors);
  out.revision(in.revision);
  PutString(in.name, out.name(), path.Field("name"), errors);
  ConvertSequence(in.phases, msgs::kMaxPhases, "phases", out.phases(), path.Field("phases"), errors,
                  PutPhase);
}

void GetMission(const wire::Mission& in, msgs::Mission& out, const FieldPath& path, Errors& errors) {
  out.vehicle_id = GetString(in.vehicle_id());
  out.revision = in.revision();
  out.name = GetString(in.name());
  ConvertSequence(in.phases(), msgs::kMaxPhases, "phases", out.phases, path.Field("phases"), errors,
                  GetPhase);
}

}  // namespace

Result<wire::Mission> ToWire(const msgs::Mission& in) {
  return ConvertMessage<wire::Mission>(in, "Mission", PutMission);
}
Result<msgs::Mission> FromWire(const wire::Mission& in) {
  return ConvertMessage<msgs::Mission>(in, "Mission", GetMission);
}

}  // namespace vfleet::transport::fastdds
