#include "common/mission/validate_mission.hpp"

#include <cmath>

#include "common/field/kinds.hpp"
#include "common/msgs/field_tree.hpp"

namespace vfleet::mission {
namespace {

std::string Index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

bool Finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

void CheckTransition(const msgs::Mission& m, const msgs::Transition& t, const std::string& path, Errors& out) {
  using msgs::ConditionKind;
  if (static_cast<int>(t.condition) > static_cast<int>(ConditionKind::kOperatorCommand)) {
    out.push_back({path + ".when", "unknown condition kind " + std::to_string(static_cast<int>(t.condition))});
    return;
  }
  if (!Finite({t.x, t.y, t.radius_m, t.distance_m, t.seconds})) out.push_back({path + ".when", "non-finite number"});
  for (const auto& p : t.polygon) {
    if (!Finite({p.x, p.y})) out.push_back({path + ".when.polygon", "non-finite vertex"});
  }
  const bool needs_polygon = t.condition == ConditionKind::kContactInPolygon || t.condition == ConditionKind::kOutsidePolygonBy;
  if (needs_polygon && (t.polygon.size() < 3 || t.polygon.size() > msgs::kMaxPolygon)) {
    out.push_back({path + ".when.polygon", "needs 3 to " + std::to_string(msgs::kMaxPolygon) + " vertices, got " +
                                               std::to_string(t.polygon.size())});
  }
  if (t.condition == ConditionKind::kWithinRadius && !(t.radius_m > 0)) out.push_back({path + ".when.within.radius_m", "must be > 0"});
  if (t.condition == ConditionKind::kTimeInPhase && t.seconds < 0) out.push_back({path + ".when.time_in_phase_s", "must be >= 0"});
  if (t.condition == ConditionKind::kOperatorCommand && t.command.empty()) out.push_back({path + ".when.operator", "empty command name"});
  if (!t.target_phase.empty()) {
    bool found = false;
    for (const auto& p : m.phases) found = found || p.name == t.target_phase;
    if (!found) out.push_back({path + ".goto", "unknown phase '" + t.target_phase + "'"});
  } else if (!t.stop_motor) {
    out.push_back({path, "does nothing: give it 'goto: PHASE' or 'stop_motor: true'"});
  }
}

}  // namespace

Errors ValidateMission(const msgs::Mission& m) {
  Errors out;
  if (m.vehicle_id.size() > msgs::kMaxIdLength) out.push_back({"vehicle_id", "longer than " + std::to_string(msgs::kMaxIdLength) + " characters"});
  if (m.phases.empty()) out.push_back({"phases", "a mission needs at least one phase"});
  if (m.phases.size() > msgs::kMaxPhases) out.push_back({"phases", "more than " + std::to_string(msgs::kMaxPhases) + " phases"});
  for (std::size_t i = 0; i < m.phases.size(); ++i) {
    const msgs::Phase& phase = m.phases[i];
    const std::string path = Index("phases", i);
    if (phase.name.empty()) out.push_back({path + ".name", "empty phase name"});
    for (std::size_t j = 0; j < i; ++j) {
      if (phase.name == m.phases[j].name) out.push_back({path + ".name", "duplicate phase name '" + phase.name + "'"});
    }
    Result<field::FieldSpec> spec = msgs::FromWire(phase.field, path);
    if (!spec) out.insert(out.end(), spec.errors().begin(), spec.errors().end());
    if (phase.transitions.size() > msgs::kMaxTransitions) out.push_back({path + ".transitions", "too many transitions"});
    for (std::size_t j = 0; j < phase.transitions.size(); ++j) {
      CheckTransition(m, phase.transitions[j], Index(path + ".transitions", j), out);
    }
    for (std::size_t j = 0; j < phase.bindings.size(); ++j) {
      const msgs::Binding& b = phase.bindings[j];
      const std::string bpath = path + ".bind." + b.name;
      if (static_cast<int>(b.kind) > static_cast<int>(msgs::BindingKind::kContactY)) out.push_back({bpath, "unknown binding kind"});
      if (!std::isfinite(b.offset_deg)) out.push_back({bpath + ".offset_deg", "non-finite"});
      if (b.contact_id.empty()) out.push_back({bpath, "no contact named"});
      if (spec.ok() && (b.node >= spec->nodes.size() || b.param >= field::ParamCount(spec->nodes[b.node].params))) {
        out.push_back({bpath, "aims at parameter " + std::to_string(b.param) + " of node " + std::to_string(b.node) +
                                  ", which the tree does not have"});
      }
    }
  }
  return out;
}

}  // namespace vfleet::mission
