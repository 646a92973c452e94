#include "common/mission/validate_mission.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <string>

#include "common/field/kinds.hpp"
#include "common/field/validate.hpp"
#include "common/mission/dead_end.hpp"
#include "common/mission/geometry.hpp"

namespace vfleet::mission {
namespace {

std::string Index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

bool Finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

void CheckTransition(const MissionSpec& m, const Transition& t, const std::string& path, Errors& out) {
  if (static_cast<int>(t.condition) > static_cast<int>(kLastConditionKind)) {
    out.push_back({path + ".when", "unknown condition kind " + std::to_string(static_cast<int>(t.condition))});
    return;
  }
  const std::string when = path + ".when." + std::string(ConditionName(t.condition));
  if (!Finite({t.x, t.y, t.radius_m, t.distance_m, t.seconds})) out.push_back({path + ".when", "non-finite number"});
  for (const auto& p : t.polygon) {
    if (!Finite({p.x, p.y})) out.push_back({when + ".polygon", "non-finite vertex"});
  }
  switch (t.condition) {
    case ConditionKind::kContactInPolygon:
    case ConditionKind::kOutsidePolygonBy:
      if (t.polygon.size() < 3 || t.polygon.size() > kMaxPolygon) {
        out.push_back({when + ".polygon", "needs 3 to " + std::to_string(kMaxPolygon) + " vertices, got " +
                                              std::to_string(t.polygon.size())});
      } else if (const auto fault = PolygonFault(PolygonOf(t.polygon))) {
        out.push_back({when + ".polygon", *fault});
      }
      if (t.condition == ConditionKind::kOutsidePolygonBy && t.distance_m < 0) {
        out.push_back({when + ".distance_m", "must be >= 0"});
      }
      break;
    case ConditionKind::kWithinRadius:
      if (!(t.radius_m > 0)) out.push_back({when + ".radius_m", "must be > 0"});
      break;
    case ConditionKind::kTimeInPhase:
      if (t.seconds < 0) out.push_back({when, "must be >= 0"});
      break;
    case ConditionKind::kOperatorCommand:
      if (t.command.empty()) out.push_back({when, "empty command name"});
      break;
    case ConditionKind::kClosestApproach:
      if (!(t.radius_m > 0)) out.push_back({when + ".within_m", "must be > 0"});
      if (!(t.seconds > 0 && t.seconds <= 3600)) out.push_back({when + ".before_s", "must be in ]0, 3600] s"});
      break;
    case ConditionKind::kDeadEnd:
      if (!t.command.empty() && !ParseDeadEnd(t.command)) {
        out.push_back({when + ".kind", "unknown dead end '" + t.command + "' (expected " +
                                           std::string(DeadEndNames()) + ", or none for any)"});
      }
      if (!(t.seconds >= 0 && t.seconds <= 3600)) out.push_back({when + ".for_s", "must be in [0, 3600] s"});
      break;
  }
  CheckName(t.contact_id, when + ".contact", out);
  CheckName(t.command, when, out);
  CheckName(t.target_phase, path + ".goto", out);
  if (!t.target_phase.empty()) {
    bool found = false;
    for (const auto& p : m.phases) found = found || p.name == t.target_phase;
    if (!found) out.push_back({path + ".goto", "unknown phase '" + t.target_phase + "'"});
  } else if (!t.stop_motor) {
    out.push_back({path, "does nothing: give it 'goto: PHASE' or 'stop_motor: true'"});
  }
}

void CheckBinding(const Binding& b, const field::FieldSpec& tree, bool tree_valid, const std::string& path,
                  Errors& out) {
  const std::string where = path + ".bind." + b.name;
  if (static_cast<int>(b.kind) > static_cast<int>(kLastBindingKind)) out.push_back({where, "unknown binding kind"});
  if (!std::isfinite(b.offset_deg)) out.push_back({where + ".offset_deg", "non-finite"});
  if (b.contact_id.empty()) out.push_back({where, "no contact named"});
  CheckName(b.name, path + ".bind", out);
  CheckName(b.contact_id, where, out);
  if (tree_valid && (b.node >= tree.nodes.size() || b.param >= field::ParamCount(tree.nodes[b.node].params))) {
    out.push_back({where, "aims at parameter " + std::to_string(b.param) + " of node " + std::to_string(b.node) +
                              ", which the tree does not have"});
  }
}

void CheckFailsafes(const MissionSpec& m, Errors& out) {
  if (m.failsafes.size() > kMaxFailsafes) {
    out.push_back({"failsafes", "more than " + std::to_string(kMaxFailsafes) + " failsafes"});
  }
  for (std::size_t i = 0; i < m.failsafes.size(); ++i) {
    const Failsafe& f = m.failsafes[i];
    if (static_cast<int>(f.trigger) > static_cast<int>(kLastFailsafeTrigger) ||
        static_cast<int>(f.action) > static_cast<int>(kLastFailsafeAction)) {
      out.push_back({Index("failsafes", i), "unknown trigger or action"});
      continue;
    }
    const std::string path = "failsafes." + std::string(FailsafeName(f.trigger));
    for (std::size_t j = 0; j < i; ++j) {
      if (m.failsafes[j].trigger == f.trigger) out.push_back({path, "declared twice"});
    }
    if (!(std::isfinite(f.after_s) && f.after_s > 0 && f.after_s <= 86400)) {
      out.push_back({path + ".after_s", "must be in ]0, 86400] s"});
    }
    CheckName(f.phase, path + ".phase", out);
    if (f.action == FailsafeAction::kPhase) {
      bool found = false;
      for (const auto& p : m.phases) found = found || p.name == f.phase;
      if (!found) out.push_back({path + ".phase", "unknown phase '" + f.phase + "'"});
    } else if (!f.phase.empty()) {
      out.push_back({path + ".phase", "given, but the action is '" + std::string(FailsafeActionName(f.action)) + "'"});
    }
    if (f.trigger == FailsafeTrigger::kStaleState && f.action != FailsafeAction::kHalt) {
      out.push_back({path + ".action", "must be halt: without its own state a boat can follow no field"});
    }
  }
}

// Phases that hand over to each other by `time_in_phase_s: 0` alone, round to where they began
// (a phase back to itself too), would change phase at every tick for ever: a phase-change event
// and a log line 10 times a second, and nothing gained. Refused at the transition that closes
// the round.
void CheckInstantRounds(const MissionSpec& m, Errors& out) {
  const std::size_t n = m.phases.size();
  auto index_of = [&](const std::string& name) {
    for (std::size_t i = 0; i < n; ++i) {
      if (m.phases[i].name == name) return i;
    }
    return n;
  };
  auto instant = [](const Transition& t) {
    return t.condition == ConditionKind::kTimeInPhase && t.seconds == 0 && !t.target_phase.empty();
  };
  enum class Mark { kNew, kOnPath, kDone };
  std::vector<Mark> mark(n, Mark::kNew);
  std::vector<std::size_t> path;
  // Depth first along instant transitions; a phase met again on the path closes a round.
  std::function<bool(std::size_t)> visit = [&](std::size_t i) {
    mark[i] = Mark::kOnPath;
    path.push_back(i);
    for (std::size_t j = 0; j < m.phases[i].transitions.size(); ++j) {
      const Transition& t = m.phases[i].transitions[j];
      if (!instant(t)) continue;
      const std::size_t next = index_of(t.target_phase);
      if (next == n || mark[next] == Mark::kDone) continue;
      if (mark[next] == Mark::kOnPath) {
        std::string round;
        for (auto k = std::find(path.begin(), path.end(), next); k != path.end(); ++k) {
          round += "'" + m.phases[*k].name + "' -> ";
        }
        round += "'" + m.phases[next].name + "'";
        out.push_back({Index(Index("phases", i) + ".transitions", j),
                       (next == i ? "goes back to its own phase on time_in_phase_s: 0"
                                  : "closes the round " + round + ", each on time_in_phase_s: 0") +
                           ": the phase would change at every tick for ever (give a time above 0; a parameter "
                           "that follows a contact is a live node)"});
        return true;
      }
      if (visit(next)) return true;
    }
    path.pop_back();
    mark[i] = Mark::kDone;
    return false;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (mark[i] == Mark::kNew && visit(i)) return;
  }
}

// Every check; the compiled trees go to `compiled` when it is given.
Errors Check(const MissionSpec& m, std::vector<field::Field>* compiled) {
  Errors out;
  CheckName(m.name, "name", out);
  if (m.phases.empty()) out.push_back({"phases", "a mission needs one or more phases"});
  if (m.phases.size() > kMaxPhases) out.push_back({"phases", "more than " + std::to_string(kMaxPhases) + " phases"});
  for (std::size_t i = 0; i < m.phases.size(); ++i) {
    const PhaseSpec& phase = m.phases[i];
    const std::string path = Index("phases", i);
    if (phase.name.empty()) out.push_back({path + ".name", "empty phase name"});
    CheckName(phase.name, path + ".name", out);
    for (std::size_t j = 0; j < i; ++j) {
      if (phase.name == m.phases[j].name) out.push_back({path + ".name", "duplicate phase name '" + phase.name + "'"});
    }
    Result<field::Field> tree = field::Compile(phase.field);
    if (!tree) {
      for (auto e : tree.errors()) {
        e.where = e.where == field::kRootPath ? path + ".field" : path + ".field." + e.where;
        out.push_back(std::move(e));
      }
    } else if (compiled) {
      compiled->push_back(*tree);
    }
    if (phase.transitions.size() > kMaxTransitions) {
      out.push_back({path + ".transitions", "more than " + std::to_string(kMaxTransitions) + " transitions"});
    }
    for (std::size_t j = 0; j < phase.transitions.size(); ++j) {
      CheckTransition(m, phase.transitions[j], Index(path + ".transitions", j), out);
    }
    if (phase.bindings.size() > kMaxBindings) {
      out.push_back({path + ".bind", "more than " + std::to_string(kMaxBindings) + " bindings"});
    }
    for (const auto& b : phase.bindings) CheckBinding(b, phase.field, tree.ok(), path, out);
  }
  if (m.phases.size() <= kMaxPhases) CheckInstantRounds(m, out);
  CheckFailsafes(m, out);
  return out;
}

}  // namespace

void CheckName(const std::string& name, const std::string& path, Errors& out) {
  if (name.size() > kMaxNameLength) {
    out.push_back({path, "longer than " + std::to_string(kMaxNameLength) + " characters"});
  }
  // A NUL would cut the name short on the wire (and two names could then meet); the other control
  // characters would garble every log and table that shows it.
  const auto control = std::find_if(name.begin(), name.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
  if (control != name.end()) {
    out.push_back({path, "contains a control character (code " + std::to_string(static_cast<unsigned char>(*control)) +
                             " at position " + std::to_string(control - name.begin()) + ")"});
  }
}

std::string_view ConditionName(ConditionKind kind) noexcept {
  switch (kind) {
    case ConditionKind::kWithinRadius: return "within";
    case ConditionKind::kContactInPolygon: return "contact_in_polygon";
    case ConditionKind::kOutsidePolygonBy: return "outside_polygon_by";
    case ConditionKind::kTimeInPhase: return "time_in_phase_s";
    case ConditionKind::kOperatorCommand: return "operator";
    case ConditionKind::kClosestApproach: return "cpa";
    case ConditionKind::kDeadEnd: return "dead_end";
  }
  return "?";
}

std::string_view FailsafeName(FailsafeTrigger trigger) noexcept {
  switch (trigger) {
    case FailsafeTrigger::kLostShore: return "lost_shore";
    case FailsafeTrigger::kStaleContacts: return "stale_contacts";
    case FailsafeTrigger::kStaleState: return "stale_state";
  }
  return "?";
}

std::optional<FailsafeTrigger> ParseFailsafeTrigger(std::string_view name) noexcept {
  for (auto t : {FailsafeTrigger::kLostShore, FailsafeTrigger::kStaleContacts, FailsafeTrigger::kStaleState}) {
    if (FailsafeName(t) == name) return t;
  }
  return std::nullopt;
}

std::string_view FailsafeActionName(FailsafeAction action) noexcept {
  switch (action) {
    case FailsafeAction::kContinue: return "continue";
    case FailsafeAction::kHalt: return "halt";
    case FailsafeAction::kPhase: return "phase";
  }
  return "?";
}

std::optional<FailsafeAction> ParseFailsafeAction(std::string_view name) noexcept {
  for (auto a : {FailsafeAction::kContinue, FailsafeAction::kHalt, FailsafeAction::kPhase}) {
    if (FailsafeActionName(a) == name) return a;
  }
  return std::nullopt;
}

std::vector<Failsafe> EffectiveFailsafes(const MissionSpec& mission) {
  std::vector<Failsafe> out = {
      {FailsafeTrigger::kLostShore, 30.0, FailsafeAction::kContinue, "", true},
      {FailsafeTrigger::kStaleContacts, 5.0, FailsafeAction::kHalt, "", true},
      {FailsafeTrigger::kStaleState, 3.0, FailsafeAction::kHalt, "", true},
  };
  for (auto& f : out) {
    for (const auto& declared : mission.failsafes) {
      if (declared.trigger == f.trigger) f = declared;
    }
  }
  return out;
}

Errors ValidateMission(const MissionSpec& mission) { return Check(mission, nullptr); }

Result<std::vector<field::Field>> CompileMission(const MissionSpec& mission) {
  std::vector<field::Field> compiled;
  Errors errors = Check(mission, &compiled);
  if (!errors.empty()) return errors;
  return compiled;
}

}  // namespace vfleet::mission
