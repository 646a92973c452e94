#include "common/transport/wire_support/bounds.hpp"

#include <string>

#include "common/transport/wire_support/checks.hpp"
#include "common/transport/wire_support/field_nodes.hpp"
#include "common/transport/wire_support/field_path.hpp"

namespace vfleet::transport {
namespace {

void String(const std::string& s, std::size_t bound, const FieldPath& path, Errors& errors) {
  if (s.size() > bound) {
    errors.push_back({path.ToString(), std::to_string(s.size()) + " characters exceed the wire bound of " +
                                           std::to_string(bound)});
  } else if (s.find('\0') != std::string::npos) {
    errors.push_back({path.ToString(), "contains a NUL character, which a wire string cannot carry"});
  }
}

template <typename E>
void Enum(E value, E last, const FieldPath& path, Errors& errors) {
  std::uint32_t ignored = 0;
  ConvertEnum(value, last, ignored, path, errors);
}

// Checks the count, then each element with `check(element, path, errors)`.
template <typename T, typename Check>
void Sequence(const std::vector<T>& items, std::size_t bound, const char* elements, const FieldPath& path,
              Errors& errors, Check check) {
  if (!CheckCount(items.size(), bound, elements, path, errors)) return;
  for (std::size_t i = 0; i < items.size(); ++i) check(items[i], path.Item(i), errors);
}

void State(const msgs::VehicleState& s, const FieldPath& path, Errors& errors) {
  String(s.vehicle_id, msgs::kMaxIdLength, path.Field("vehicle_id"), errors);
  Enum(s.kind, vehicle::kLastVesselKind, path.Field("kind"), errors);
}

void Contact(const msgs::Contact& c, const FieldPath& path, Errors& errors) {
  String(c.contact_id, msgs::kMaxNameLength, path.Field("contact_id"), errors);
  Enum(c.source, msgs::ContactSource::kFleet, path.Field("source"), errors);
  String(c.name, msgs::kMaxNameLength, path.Field("name"), errors);
}

void Node(const field::SpecNode& n, const FieldPath& path, Errors& errors) {
  if (CheckCount(n.children.size(), msgs::kMaxNodeChildren, "children", path.Field("children"), errors)) {
    const FieldPath children = path.Field("children");
    for (std::size_t i = 0; i < n.children.size(); ++i) CheckChildIndex(n.children[i], children.Item(i), errors);
  }
}

void Transition(const mission::Transition& t, const FieldPath& path, Errors& errors) {
  Enum(t.condition, mission::kLastConditionKind, path.Field("condition"), errors);
  CheckCount(t.polygon.size(), msgs::kMaxPolygon, "vertices", path.Field("polygon"), errors);
  String(t.contact_id, msgs::kMaxNameLength, path.Field("contact_id"), errors);
  String(t.command, msgs::kMaxNameLength, path.Field("command"), errors);
  String(t.target_phase, msgs::kMaxNameLength, path.Field("target_phase"), errors);
}

void Binding(const mission::Binding& b, const FieldPath& path, Errors& errors) {
  String(b.name, msgs::kMaxNameLength, path.Field("name"), errors);
  Enum(b.kind, mission::kLastBindingKind, path.Field("kind"), errors);
  String(b.contact_id, msgs::kMaxNameLength, path.Field("contact_id"), errors);
}

void Phase(const mission::PhaseSpec& p, const FieldPath& path, Errors& errors) {
  String(p.name, msgs::kMaxNameLength, path.Field("name"), errors);
  const FieldPath field = path.Field("field");
  Sequence(p.field.nodes, msgs::kMaxFieldNodes, "nodes", field.Field("nodes"), errors, Node);
  Sequence(p.transitions, msgs::kMaxTransitions, "transitions", path.Field("transitions"), errors, Transition);
  Sequence(p.bindings, msgs::kMaxBindings, "bindings", path.Field("bindings"), errors, Binding);
}

void Failsafe(const mission::Failsafe& f, const FieldPath& path, Errors& errors) {
  Enum(f.trigger, mission::kLastFailsafeTrigger, path.Field("trigger"), errors);
  Enum(f.action, mission::kLastFailsafeAction, path.Field("action"), errors);
  String(f.phase, msgs::kMaxNameLength, path.Field("phase"), errors);
}

template <typename T, typename Check>
Errors Run(const T& value, const char* type_name, Check check) {
  Errors errors;
  check(value, FieldPath(type_name), errors);
  return errors;
}

}  // namespace

Errors WireBoundErrors(const msgs::VehicleState& value) { return Run(value, "VehicleState", State); }

Errors WireBoundErrors(const msgs::FleetState& value) {
  return Run(value, "FleetState", [](const msgs::FleetState& f, const FieldPath& path, Errors& errors) {
    Sequence(f.states, msgs::kMaxFleet, "states", path.Field("states"), errors, State);
    Sequence(f.contact_sources, msgs::kMaxContactSources, "contact_sources", path.Field("contact_sources"), errors,
             [](const msgs::ContactSourceStep& c, const FieldPath& p, Errors& e) {
               String(c.source_id, msgs::kMaxIdLength, p.Field("source_id"), e);
             });
  });
}

Errors WireBoundErrors(const msgs::ActuatorCommand& value) {
  return Run(value, "ActuatorCommand", [](const msgs::ActuatorCommand& c, const FieldPath& path, Errors& errors) {
    String(c.vehicle_id, msgs::kMaxIdLength, path.Field("vehicle_id"), errors);
  });
}

Errors WireBoundErrors(const msgs::SimClock& value) {
  return Run(value, "SimClock", [](const msgs::SimClock& c, const FieldPath& path, Errors& errors) {
    Enum(c.mode, msgs::ClockMode::kLockStep, path.Field("mode"), errors);
  });
}

Errors WireBoundErrors(const msgs::Wind&) { return {}; }

Errors WireBoundErrors(const msgs::ContactList& value) {
  return Run(value, "ContactList", [](const msgs::ContactList& l, const FieldPath& path, Errors& errors) {
    String(l.source_id, msgs::kMaxIdLength, path.Field("source_id"), errors);
    Sequence(l.contacts, msgs::kMaxContacts, "contacts", path.Field("contacts"), errors, Contact);
  });
}

Errors WireBoundErrors(const msgs::Mission& value) {
  return Run(value, "Mission", [](const msgs::Mission& m, const FieldPath& path, Errors& errors) {
    String(m.vehicle_id, msgs::kMaxIdLength, path.Field("vehicle_id"), errors);
    String(m.spec.name, msgs::kMaxNameLength, path.Field("name"), errors);
    Sequence(m.spec.phases, msgs::kMaxPhases, "phases", path.Field("phases"), errors, Phase);
    Sequence(m.spec.failsafes, msgs::kMaxFailsafes, "failsafes", path.Field("failsafes"), errors, Failsafe);
    CheckCount(m.resume.bound.size(), msgs::kMaxBindings, "values", path.Field("resume").Field("bound"), errors);
  });
}

Errors WireBoundErrors(const msgs::BoatStatus& value) {
  return Run(value, "BoatStatus", [](const msgs::BoatStatus& s, const FieldPath& path, Errors& errors) {
    String(s.vehicle_id, msgs::kMaxIdLength, path.Field("vehicle_id"), errors);
    String(s.mission_name, msgs::kMaxNameLength, path.Field("mission_name"), errors);
    String(s.phase, msgs::kMaxNameLength, path.Field("phase"), errors);
    Enum(s.mode, msgs::BoatMode::kAborted, path.Field("mode"), errors);
    String(s.nearest_contact, msgs::kMaxNameLength, path.Field("nearest_contact"), errors);
    String(s.rejection, msgs::kMaxTextLength, path.Field("rejection"), errors);
    CheckCount(s.bound.size(), msgs::kMaxBindings, "values", path.Field("bound"), errors);
    String(s.failsafe, msgs::kMaxNameLength, path.Field("failsafe"), errors);
    String(s.dead_end, msgs::kMaxNameLength, path.Field("dead_end"), errors);
  });
}

Errors WireBoundErrors(const msgs::FleetCommand& value) {
  return Run(value, "FleetCommand", [](const msgs::FleetCommand& c, const FieldPath& path, Errors& errors) {
    String(c.target, msgs::kMaxIdLength, path.Field("target"), errors);
    Enum(c.kind, msgs::FleetCommandKind::kOperator, path.Field("kind"), errors);
    String(c.argument, msgs::kMaxNameLength, path.Field("argument"), errors);
  });
}

Errors WireBoundErrors(const msgs::Heartbeat& value) {
  return Run(value, "Heartbeat", [](const msgs::Heartbeat& h, const FieldPath& path, Errors& errors) {
    String(h.source, msgs::kMaxIdLength, path.Field("source"), errors);
  });
}

Errors WireBoundErrors(const msgs::Event& value) {
  return Run(value, "Event", [](const msgs::Event& e, const FieldPath& path, Errors& errors) {
    Enum(e.kind, msgs::kLastEventKind, path.Field("kind"), errors);
    String(e.source, msgs::kMaxNameLength, path.Field("source"), errors);
    String(e.subject, msgs::kMaxNameLength, path.Field("subject"), errors);
    String(e.other, msgs::kMaxNameLength, path.Field("other"), errors);
    String(e.detail, msgs::kMaxTextLength, path.Field("detail"), errors);
  });
}

}  // namespace vfleet::transport
