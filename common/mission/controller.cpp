#include "common/mission/controller.hpp"

#include <cmath>

#include "common/core/angles.hpp"
#include "common/field/kinds.hpp"
#include "common/mission/validate_mission.hpp"

namespace vfleet::mission {
namespace {

const ContactView* Find(const Situation& s, const std::string& id) {
  for (const auto& c : s.contacts) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

}  // namespace

Result<MissionController> MissionController::Create(MissionSpec mission) {
  Result<std::vector<field::Field>> fields = CompileMission(mission);
  if (!fields) return fields.errors();
  std::vector<CompiledPhase> phases;
  for (std::size_t i = 0; i < mission.phases.size(); ++i) {
    CompiledPhase c{fields.value()[i], {}};
    for (const auto& t : mission.phases[i].transitions) {
      Polygon poly;
      for (const auto& v : t.polygon) poly.emplace_back(v.x, v.y);
      c.polygons.push_back(std::move(poly));
    }
    phases.push_back(std::move(c));
  }
  return MissionController(std::move(mission), std::move(phases));
}

MissionController::MissionController(MissionSpec mission, std::vector<CompiledPhase> phases)
    : mission_(std::move(mission)), phases_(std::move(phases)) {}

void MissionController::Enter(std::size_t phase, const Situation& s, Decision& d) {
  current_ = phase;
  entered_at_s_ = s.t_s;
  motor_stopped_ = false;
  d.phase_changed = true;
  CompiledPhase& c = phases_[phase];
  const PhaseSpec& p = mission_.phases[phase];
  if (p.bindings.empty()) return;
  field::FieldSpec bound = p.field;
  for (const auto& b : p.bindings) {
    const ContactView* contact = Find(s, b.contact_id);
    if (!contact) {
      d.notes.push_back("phase '" + p.name + "': $" + b.name + " needs contact '" + b.contact_id +
                        "', which is not in sight; its placeholder is kept");
      continue;
    }
    double value = 0;
    switch (b.kind) {
      case BindingKind::kContactCourseDeg: value = RadToDeg(contact->course_rad) + b.offset_deg; break;
      case BindingKind::kBearingToContactDeg: {
        const Eigen::Vector2d d2 = contact->position - s.position;
        value = RadToDeg(std::atan2(d2.y(), d2.x())) + b.offset_deg;
        break;
      }
      case BindingKind::kContactX: value = contact->position.x() + b.offset_deg; break;
      case BindingKind::kContactY: value = contact->position.y() + b.offset_deg; break;
    }
    field::SetParam(bound.nodes[b.node].params, b.param, value);
    d.notes.push_back("phase '" + p.name + "': $" + b.name + " = " + std::to_string(value));
  }
  Result<field::Field> f = field::Compile(bound);
  if (f) {
    c.field = *f;
  } else {
    d.notes.push_back("phase '" + p.name + "': bound tree refused (" + ToString(f.errors()) +
                      "); the placeholder tree is used");
  }
}

bool MissionController::Holds(const Transition& t, const Polygon& polygon, const Situation& s) const {
  switch (t.condition) {
    case ConditionKind::kWithinRadius:
      return (s.position - Eigen::Vector2d(t.x, t.y)).norm() <= t.radius_m;
    case ConditionKind::kContactInPolygon:
      for (const auto& c : s.contacts) {
        if ((t.contact_id.empty() || c.id == t.contact_id) && Inside(polygon, c.position)) return true;
      }
      return false;
    case ConditionKind::kOutsidePolygonBy:
      return DistanceOutside(polygon, s.position) > t.distance_m;
    case ConditionKind::kTimeInPhase:
      return s.t_s - entered_at_s_ >= t.seconds;
    case ConditionKind::kOperatorCommand:
      for (const auto& cmd : s.operator_commands) {
        if (cmd == t.command) return true;
      }
      return false;
  }
  return false;
}

Decision MissionController::Step(const Situation& s) {
  Decision d;
  if (!started_) {
    started_ = true;
    Enter(0, s, d);
  }
  // At most one phase change per tick, so a chain of instantly true conditions still shows
  // each phase for one tick and cannot loop forever.
  const PhaseSpec& phase = mission_.phases[current_];
  for (std::size_t i = 0; i < phase.transitions.size(); ++i) {
    const Transition& t = phase.transitions[i];
    if (t.target_phase.empty() && motor_stopped_) continue;  // its only action is done
    if (!Holds(t, phases_[current_].polygons[i], s)) continue;
    if (t.stop_motor) motor_stopped_ = true;
    if (!t.target_phase.empty()) {
      for (std::size_t j = 0; j < mission_.phases.size(); ++j) {
        if (mission_.phases[j].name == t.target_phase) {
          const bool stop = t.stop_motor;
          Enter(j, s, d);
          motor_stopped_ = stop;
          break;
        }
      }
    }
    break;
  }
  d.field = &phases_[current_].field;
  d.stop_motor = mission_.phases[current_].stop_motor || motor_stopped_;
  d.phase = mission_.phases[current_].name;
  return d;
}

}  // namespace vfleet::mission
