#include "common/transport/fastdds/convert_mission.hpp"

#include "common/transport/wire_support/field_nodes.hpp"
#include "common/transport/wire_support/member_count.hpp"
#include "common/transport/fastdds/wire_bounds.hpp"

namespace vfleet::transport::fastdds {
namespace {

// The contract this file converts: the shape of the messages, and the IDL bounds and enumerators
// that must equal messages.hpp's.
VFLEET_ASSERT_MEMBERS(field::SpecNode, 2);
VFLEET_ASSERT_MEMBERS(field::FieldSpec, 1);
VFLEET_ASSERT_MEMBERS(mission::Point2, 2);
VFLEET_ASSERT_MEMBERS(mission::Transition, 11);
VFLEET_ASSERT_MEMBERS(mission::Binding, 6);
VFLEET_ASSERT_MEMBERS(mission::PhaseSpec, 5);
VFLEET_ASSERT_MEMBERS(mission::MissionSpec, 3);
VFLEET_ASSERT_MEMBERS(mission::Failsafe, 5);
VFLEET_ASSERT_MEMBERS(mission::ResumePoint, 5);
VFLEET_ASSERT_MEMBERS(msgs::Mission, 4);
VFLEET_ASSERT_WIRE_STRING(Failsafe, phase_name, msgs::kMaxNameLength);
static_assert(msgs::kMaxFailsafes == wire::MAX_FAILSAFES);
static_assert(static_cast<std::uint32_t>(mission::kLastFailsafeTrigger) == wire::FAILSAFE_STALE_STATE);
static_assert(static_cast<std::uint32_t>(mission::kLastFailsafeAction) == wire::FAILSAFE_PHASE);
VFLEET_ASSERT_WIRE_STRING(Mission, vehicle_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(Mission, name, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Phase, name, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Transition, contact_id, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Transition, command, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Transition, target_phase, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Binding, name, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Binding, contact_id, msgs::kMaxNameLength);
static_assert(static_cast<std::uint32_t>(mission::kLastConditionKind) == wire::CONDITION_DEAD_END);
static_assert(static_cast<std::uint32_t>(mission::kLastBindingKind) == wire::BINDING_CONTACT_Y);
static_assert(msgs::kMaxFieldNodes == wire::MAX_FIELD_NODES);
static_assert(msgs::kMaxNodeChildren == wire::MAX_NODE_CHILDREN);
static_assert(msgs::kMaxPhases == wire::MAX_PHASES);
static_assert(msgs::kMaxTransitions == wire::MAX_TRANSITIONS);
static_assert(msgs::kMaxPolygon == wire::MAX_POLYGON);
static_assert(msgs::kMaxBindings == wire::MAX_BINDINGS);

// Which nodes make a valid tree is the mission checks' business (on the boat); the transport
// enforces the wire's bounds and refuses kinds no FieldSpec has (wire_support/field_nodes.hpp).
void PutNode(const field::SpecNode& in, wire::FieldNode& out, const FieldPath& path, Errors& errors) {
  const WireNodeParams params = WireParamsOf(in);
  out.kind(params.kind);
  out.a(params.a);
  out.b(params.b);
  const FieldPath children = path.Field("children");
  if (!CheckCount(in.children.size(), msgs::kMaxNodeChildren, "children", children, errors)) return;
  out.children().resize(in.children.size());
  for (std::size_t i = 0; i < in.children.size(); ++i) {
    if (CheckChildIndex(in.children[i], children.Item(i), errors)) {
      out.children()[i] = static_cast<std::uint16_t>(in.children[i]);
    }
  }
}

void GetNode(const wire::FieldNode& in, field::SpecNode& out, const FieldPath& path, Errors& errors) {
  NodeParamsFromWire({in.kind(), in.a(), in.b()}, out.params, path, errors);
  if (CheckCount(in.children().size(), msgs::kMaxNodeChildren, "children", path.Field("children"), errors)) {
    out.children.assign(in.children().begin(), in.children().end());
  }
}

void PutPoint(const mission::Point2& in, wire::Point2& out, const FieldPath& /*path*/, Errors& /*errors*/) {
  out.x(in.x);
  out.y(in.y);
}

void GetPoint(const wire::Point2& in, mission::Point2& out, const FieldPath& /*path*/, Errors& /*errors*/) {
  out.x = in.x();
  out.y = in.y();
}

void PutTransition(const mission::Transition& in, wire::Transition& out, const FieldPath& path, Errors& errors) {
  ConvertEnum(in.condition, mission::kLastConditionKind, out.condition(), path.Field("condition"),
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

void GetTransition(const wire::Transition& in, mission::Transition& out, const FieldPath& path, Errors& errors) {
  ConvertEnum(in.condition(), wire::CONDITION_DEAD_END, out.condition, path.Field("condition"),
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

void PutBinding(const mission::Binding& in, wire::Binding& out, const FieldPath& path, Errors& errors) {
  PutString(in.name, out.name(), path.Field("name"), errors);
  ConvertEnum(in.kind, mission::kLastBindingKind, out.kind(), path.Field("kind"), errors);
  PutString(in.contact_id, out.contact_id(), path.Field("contact_id"), errors);
  out.offset_deg(in.offset_deg);
  out.node(in.node);
  out.param(in.param);
}

void GetBinding(const wire::Binding& in, mission::Binding& out, const FieldPath& path, Errors& errors) {
  out.name = GetString(in.name());
  ConvertEnum(in.kind(), wire::BINDING_CONTACT_Y, out.kind, path.Field("kind"), errors);
  out.contact_id = GetString(in.contact_id());
  out.offset_deg = in.offset_deg();
  out.node = in.node();
  out.param = in.param();
}

void PutPhase(const mission::PhaseSpec& in, wire::Phase& out, const FieldPath& path, Errors& errors) {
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

void GetPhase(const wire::Phase& in, mission::PhaseSpec& out, const FieldPath& path, Errors& errors) {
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

void PutFailsafe(const mission::Failsafe& in, wire::Failsafe& out, const FieldPath& path, Errors& errors) {
  ConvertEnum(in.trigger, mission::kLastFailsafeTrigger, out.trigger(), path.Field("trigger"), errors);
  out.after_s(in.after_s);
  ConvertEnum(in.action, mission::kLastFailsafeAction, out.action(), path.Field("action"), errors);
  PutString(in.phase, out.phase_name(), path.Field("phase"), errors);
  out.resume(in.resume);
}

void GetFailsafe(const wire::Failsafe& in, mission::Failsafe& out, const FieldPath& path, Errors& errors) {
  ConvertEnum(in.trigger(), wire::FAILSAFE_STALE_STATE, out.trigger, path.Field("trigger"), errors);
  out.after_s = in.after_s();
  ConvertEnum(in.action(), wire::FAILSAFE_PHASE, out.action, path.Field("action"), errors);
  out.phase = GetString(in.phase_name());
  out.resume = in.resume();
}

void CopyNumber(double in, double& out, const FieldPath& /*path*/, Errors& /*errors*/) { out = in; }

void PutResume(const mission::ResumePoint& in, wire::ResumePoint& out, const FieldPath& path, Errors& errors) {
  out.valid(in.valid);
  out.phase_index(in.phase_index);
  out.phase_since_ns(in.phase_since_ns);
  ConvertSequence(in.bound, msgs::kMaxBindings, "values", out.bound(), path.Field("bound"), errors, CopyNumber);
  out.motor_stopped(in.motor_stopped);
}

void GetResume(const wire::ResumePoint& in, mission::ResumePoint& out, const FieldPath& path, Errors& errors) {
  out.valid = in.valid();
  out.phase_index = in.phase_index();
  out.phase_since_ns = in.phase_since_ns();
  ConvertSequence(in.bound(), msgs::kMaxBindings, "values", out.bound, path.Field("bound"), errors, CopyNumber);
  out.motor_stopped = in.motor_stopped();
}

void PutMission(const msgs::Mission& in, wire::Mission& out, const FieldPath& path, Errors& errors) {
  PutString(in.vehicle_id, out.vehicle_id(), path.Field("vehicle_id"), errors);
  out.revision(in.revision);
  PutString(in.spec.name, out.name(), path.Field("name"), errors);
  ConvertSequence(in.spec.phases, msgs::kMaxPhases, "phases", out.phases(), path.Field("phases"), errors,
                  PutPhase);
  ConvertSequence(in.spec.failsafes, msgs::kMaxFailsafes, "failsafes", out.failsafes(), path.Field("failsafes"),
                  errors, PutFailsafe);
  PutResume(in.resume, out.resume_at(), path.Field("resume"), errors);
}

void GetMission(const wire::Mission& in, msgs::Mission& out, const FieldPath& path, Errors& errors) {
  out.vehicle_id = GetString(in.vehicle_id());
  out.revision = in.revision();
  out.spec.name = GetString(in.name());
  ConvertSequence(in.phases(), msgs::kMaxPhases, "phases", out.spec.phases, path.Field("phases"), errors,
                  GetPhase);
  ConvertSequence(in.failsafes(), msgs::kMaxFailsafes, "failsafes", out.spec.failsafes, path.Field("failsafes"),
                  errors, GetFailsafe);
  GetResume(in.resume_at(), out.resume, path.Field("resume"), errors);
}

}  // namespace

Result<wire::Mission> ToWire(const msgs::Mission& in) {
  return ConvertMessage<wire::Mission>(in, "Mission", PutMission);
}
Result<msgs::Mission> FromWire(const wire::Mission& in) {
  return ConvertMessage<msgs::Mission>(in, "Mission", GetMission);
}

}  // namespace vfleet::transport::fastdds
