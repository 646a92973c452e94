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

Result<MissionController> MissionController::Create(MissionSpec mission, const ResumePoint& resume) {
  Result<std::vector<field::Field>> fields = CompileMission(mission);
  if (!fields) return fields.errors();
  std::vector<CompiledPhase> phases;
  for (std::size_t i = 0; i < mission.phases.size(); ++i) {
    CompiledPhase c{fields.value()[i], {}};
    for (const auto& t : mission.phases[i].transitions) c.polygons.push_back(PolygonOf(t.polygon));
    phases.push_back(std::move(c));
  }
  MissionController controller(std::move(mission), std::move(phases));
  const auto& ps = controller.mission_.phases;
  if (resume.valid && resume.phase_index < ps.size() && resume.bound.size() == ps[resume.phase_index].bindings.size()) {
    std::string why;
    if (controller.Bind(resume.phase_index, resume.bound, why)) {
      controller.current_ = resume.phase_index;
      controller.entered_at_s_ = static_cast<double>(resume.phase_since_ns) * 1e-9;
      controller.bound_ = resume.bound;
      controller.motor_stopped_ = resume.motor_stopped;
      controller.started_ = true;
      controller.resumed_ = true;
    }
  }
  return controller;
}

MissionController::MissionController(MissionSpec mission, std::vector<CompiledPhase> phases)
    : mission_(std::move(mission)), phases_(std::move(phases)) {}

bool MissionController::Bind(std::size_t phase, const std::vector<double>& bound, std::string& why) {
  const PhaseSpec& p = mission_.phases[phase];
  if (p.bindings.empty()) return true;
  field::FieldSpec tree = p.field;
  for (std::size_t i = 0; i < p.bindings.size(); ++i) {
    field::SetParam(tree.nodes[p.bindings[i].node].params, p.bindings[i].param, bound[i]);
  }
  Result<field::Field> f = field::Compile(tree);
  if (!f) {
    why = ToString(f.errors());
    return false;
  }
  phases_[phase].field = *f;
  return true;
}

void MissionController::Enter(std::size_t phase, const Situation& s, Decision& d) {
  current_ = phase;
  entered_at_s_ = s.t_s;
  motor_stopped_ = false;
  d.phase_changed = true;
  const PhaseSpec& p = mission_.phases[phase];
  bound_.clear();
  if (p.bindings.empty()) return;
  for (const auto& b : p.bindings) {
    // A binding whose contact is not in sight keeps its placeholder.
    double value = field::GetParam(p.field.nodes[b.node].params, b.param);
    const ContactView* contact = Find(s, b.contact_id);
    if (!contact) {
      d.notes.push_back("phase '" + p.name + "': $" + b.name + " needs contact '" + b.contact_id +
                        "', which is not in sight; its placeholder is kept");
    } else {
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
      d.notes.push_back("phase '" + p.name + "': $" + b.name + " = " + std::to_string(value));
    }
    bound_.push_back(value);
  }
  std::string why;
  if (!Bind(phase, bound_, why)) {
    d.notes.push_back("phase '" + p.name + "': bound tree refused (" + why + "); the placeholder tree is used");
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
    case ConditionKind::kClosestApproach:
      for (const auto& c : s.contacts) {
        if (!t.contact_id.empty() && c.id != t.contact_id) continue;
        const Eigen::Vector2d v = c.has_intent ? c.intent
                                               : Eigen::Vector2d(c.speed_mps * std::cos(c.course_rad),
                                                                 c.speed_mps * std::sin(c.course_rad));
        const Approach a = ClosestApproach(s.position, s.velocity, c.position, v);
        if (a.distance_m <= t.radius_m && a.in_s <= t.seconds) return true;
      }
      return false;
    case ConditionKind::kDeadEnd:
      return s.dead_end.kind != DeadEndKind::kNone &&
             (t.command.empty() || t.command == DeadEndName(s.dead_end.kind)) &&
             s.t_s - s.dead_end.since_s >= t.seconds;
  }
  return false;
}

Decision MissionController::Step(const Situation& s) {
  Decision d;
  bool entered = false;
  if (!started_) {
    started_ = true;
    Enter(0, s, d);
    entered = true;
  } else if (resumed_) {
    resumed_ = false;
    d.phase_changed = true;
    d.notes.push_back("resumed phase '" + phase() + "', entered at t=" + std::to_string(entered_at_s_) + " s");
  }
  // At most one phase change per tick, so a chain of instantly true conditions still shows
  // each phase for one tick and cannot loop forever; the first phase too.
  const PhaseSpec& phase = mission_.phases[current_];
  for (std::size_t i = 0; !entered && i < phase.transitions.size(); ++i) {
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
          interrupted_.reset();  // a transition out of a failsafe's phase ends the failsafe's hold on it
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

bool MissionController::EnterFailsafePhase(const std::string& name, const Situation& s, Decision& d) {
  for (std::size_t j = 0; j < mission_.phases.size(); ++j) {
    if (mission_.phases[j].name != name) continue;
    if (!interrupted_) interrupted_ = Place{current_, entered_at_s_, bound_, motor_stopped_};
    started_ = true;
    resumed_ = false;
    Enter(j, s, d);
    d.field = &phases_[current_].field;
    d.stop_motor = mission_.phases[current_].stop_motor;
    d.phase = mission_.phases[current_].name;
    return true;
  }
  return false;
}

void MissionController::LeaveFailsafePhase(bool resume, Decision& d) {
  if (!interrupted_) return;
  const Place back = *interrupted_;
  interrupted_.reset();
  if (!resume) return;
  std::string why;
  if (!Bind(back.phase, back.bound, why)) return;
  current_ = back.phase;
  entered_at_s_ = back.entered_at_s;
  bound_ = back.bound;
  motor_stopped_ = back.motor_stopped;
  d.phase_changed = true;
  d.field = &phases_[current_].field;
  d.stop_motor = mission_.phases[current_].stop_motor || motor_stopped_;
  d.phase = mission_.phases[current_].name;
}

ResumePoint MissionController::resume_point() const {
  ResumePoint r;
  if (!started_) return r;
  r.valid = true;
  const bool held = interrupted_.has_value();
  r.phase_index = static_cast<std::uint32_t>(held ? interrupted_->phase : current_);
  r.phase_since_ns = static_cast<std::uint64_t>(std::llround((held ? interrupted_->entered_at_s : entered_at_s_) * 1e9));
  r.bound = held ? interrupted_->bound : bound_;
  r.motor_stopped = held ? interrupted_->motor_stopped : motor_stopped_;
  return r;
}

}  // namespace vfleet::mission
