#include "common/mission/mission_yaml.hpp"

#include <algorithm>
#include <map>

#include "common/config/yaml_reader.hpp"
#include "common/field/yaml_codec.hpp"
#include "common/mission/validate_mission.hpp"

namespace vfleet::mission {
namespace {

using config::MapReader;

std::string Index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

// The line of each part of the file that a validation error may name, by path.
class Lines {
 public:
  void Note(const std::string& path, const YAML::Node& node) {
    if (node.Mark().line >= 0) lines_[path] = node.Mark().line + 1;
  }
  // " (line N)" of the longest noted path that `where` starts with, or "".
  std::string Of(const std::string& where) const {
    std::string best;
    int line = -1;
    for (const auto& [path, l] : lines_) {
      const bool prefix = where.compare(0, path.size(), path) == 0 &&
                          (where.size() == path.size() || where[path.size()] == '.' || where[path.size()] == '[');
      if (prefix && path.size() >= best.size()) {
        best = path;
        line = l;
      }
    }
    return line < 0 ? std::string() : " (line " + std::to_string(line) + ")";
  }

 private:
  std::map<std::string, int> lines_;
};

std::vector<Point2> ToPoints(const std::vector<Eigen::Vector2d>& points) {
  std::vector<Point2> out;
  for (const auto& p : points) out.push_back({p.x(), p.y()});
  return out;
}

void ReadCondition(const YAML::Node& node, const std::string& path, Transition& t, Errors& errors) {
  if (!node.IsMap() || node.size() != 1) {
    errors.push_back({path, "expected one condition: within, contact_in_polygon, outside_polygon_by, "
                            "time_in_phase_s, operator, cpa or dead_end" + config::LineOf(node)});
    return;
  }
  const std::string kind = node.begin()->first.Scalar();
  const YAML::Node body = node.begin()->second;
  const std::string sub = path + "." + kind;
  if (kind == "within") {
    t.condition = ConditionKind::kWithinRadius;
    MapReader r(body, sub, errors);
    t.x = r.Number("x", config::Need::kRequired).value_or(0);
    t.y = r.Number("y", config::Need::kRequired).value_or(0);
    t.radius_m = r.Number("radius_m", config::Need::kRequired).value_or(0);
    r.Finish();
  } else if (kind == "contact_in_polygon") {
    t.condition = ConditionKind::kContactInPolygon;
    MapReader r(body, sub, errors);
    t.contact_id = r.String("contact", "");
    t.polygon = ToPoints(r.Points("polygon", config::Need::kRequired).value_or(std::vector<Eigen::Vector2d>{}));
    r.Finish();
  } else if (kind == "outside_polygon_by") {
    t.condition = ConditionKind::kOutsidePolygonBy;
    MapReader r(body, sub, errors);
    t.polygon = ToPoints(r.Points("polygon", config::Need::kRequired).value_or(std::vector<Eigen::Vector2d>{}));
    t.distance_m = r.Number("distance_m", config::Need::kRequired).value_or(0);
    r.Finish();
  } else if (kind == "time_in_phase_s") {
    t.condition = ConditionKind::kTimeInPhase;
    if (!config::ReadFiniteNumber(body, t.seconds)) {
      errors.push_back({sub, "expected a number of seconds" + config::LineOf(body)});
    }
  } else if (kind == "operator") {
    t.condition = ConditionKind::kOperatorCommand;
    if (!body.IsScalar() || body.Scalar().empty()) {
      errors.push_back({sub, "expected the operator command's name" + config::LineOf(body)});
    } else {
      t.command = body.Scalar();
    }
  } else if (kind == "cpa") {
    t.condition = ConditionKind::kClosestApproach;
    MapReader r(body, sub, errors);
    t.contact_id = r.String("contact", "");
    t.radius_m = r.Number("within_m", config::Need::kRequired).value_or(0);
    t.seconds = r.Number("before_s", config::Need::kRequired).value_or(0);
    r.Finish();
  } else if (kind == "dead_end") {
    t.condition = ConditionKind::kDeadEnd;
    MapReader r(body, sub, errors);
    t.command = r.String("kind", "");
    t.seconds = r.Number("for_s", config::Need::kOptional).value_or(0);
    r.Finish();
  } else {
    errors.push_back({sub, "unknown condition '" + kind + "' (expected within, contact_in_polygon, "
                           "outside_polygon_by, time_in_phase_s, operator, cpa or dead_end)" + config::LineOf(node)});
  }
}

// The phase's `bind:` map, in file order (each named once: duplicate keys are refused).
std::vector<Binding> ReadBindings(const YAML::Node& node, const std::string& path, Lines& lines, Errors& errors) {
  std::vector<Binding> named;
  if (!node.IsDefined()) return named;
  if (!node.IsMap()) {
    errors.push_back({path, "expected a map of name: {course_of|bearing_to|x_of|y_of: CONTACT}" + config::LineOf(node)});
    return named;
  }
  for (const auto& kv : node) {
    Binding b;
    b.name = kv.first.Scalar();
    const std::string sub = path + "." + b.name;
    lines.Note(sub, kv.first);
    MapReader r(kv.second, sub, errors);
    int kinds = 0;
    const std::pair<const char*, BindingKind> options[] = {{"course_of", BindingKind::kContactCourseDeg},
                                                           {"bearing_to", BindingKind::kBearingToContactDeg},
                                                           {"x_of", BindingKind::kContactX},
                                                           {"y_of", BindingKind::kContactY}};
    for (const auto& [key, kind] : options) {
      if (auto id = r.String(key, config::Need::kOptional)) {
        b.kind = kind;
        b.contact_id = *id;
        ++kinds;
      }
    }
    b.offset_deg = r.Number("offset_deg", 0.0);
    if (r.ok() && kinds != 1) errors.push_back({sub, "needs exactly one of course_of, bearing_to, x_of, y_of"});
    r.Finish();
    named.push_back(b);
  }
  return named;
}

void ReadTransitions(MapReader& r, PhaseSpec& phase, Lines& lines, Errors& errors) {
  const YAML::Node transitions = r.Node("transitions");
  if (!transitions.IsDefined()) return;
  if (!transitions.IsSequence()) {
    r.Fail("transitions", "expected a list" + config::LineOf(transitions));
    return;
  }
  for (std::size_t j = 0; j < transitions.size(); ++j) {
    const std::string tpath = Index(r.PathOf("transitions"), j);
    lines.Note(tpath, transitions[j]);
    MapReader tr(transitions[j], tpath, errors);
    Transition t;
    const YAML::Node when = tr.Node("when");
    if (!when.IsDefined()) {
      if (tr.ok()) tr.Fail("when", "missing (the condition)");
    } else {
      ReadCondition(when, tr.PathOf("when"), t, errors);
    }
    t.target_phase = tr.String("goto", "");
    t.stop_motor = tr.Bool("stop_motor", false);
    tr.Finish();
    phase.transitions.push_back(std::move(t));
  }
}

PhaseSpec ReadPhase(const YAML::Node& node, const std::string& path, Lines& lines, Errors& errors) {
  lines.Note(path, node);
  MapReader r(node, path, errors);
  PhaseSpec phase;
  phase.name = r.String("name", config::Need::kRequired).value_or("");
  phase.stop_motor = r.Bool("stop_motor", false);
  const std::vector<Binding> named = ReadBindings(r.Node("bind"), r.PathOf("bind"), lines, errors);
  std::vector<std::string> variables;
  for (const auto& b : named) variables.push_back(b.name);
  const YAML::Node field_node = r.Node("field");
  if (!field_node.IsDefined()) {
    if (r.ok()) r.Fail("field", "missing (the phase's field tree)");
  } else {
    Result<field::ParsedField> parsed = field::ParseFieldNodeWithVariables(field_node, r.PathOf("field"), variables);
    if (!parsed) {
      errors.insert(errors.end(), parsed.errors().begin(), parsed.errors().end());
    } else {
      phase.field = parsed->spec;
      // One binding per use of a variable: each sets one parameter of one node.
      for (const auto& ref : parsed->refs) {
        for (const auto& b : named) {
          if (b.name != ref.variable) continue;
          Binding bound = b;
          bound.node = static_cast<std::uint16_t>(ref.node);
          bound.param = ref.param;
          phase.bindings.push_back(bound);
        }
      }
      // A binding the tree never uses is a typo of a `$name` or a leftover: refused like a
      // `$name` that is not bound, rather than dropped unseen.
      for (const auto& b : named) {
        const bool used = std::any_of(parsed->refs.begin(), parsed->refs.end(),
                                      [&](const auto& ref) { return ref.variable == b.name; });
        if (!used) {
          errors.push_back({r.PathOf("bind") + "." + b.name,
                            "bound but not used: the phase's field has no $" + b.name});
        }
      }
    }
  }
  ReadTransitions(r, phase, lines, errors);
  r.Finish();
  return phase;
}

// failsafes: {lost_shore: {after_s: 30, phase: hold}, stale_contacts: {after_s: 5, action: halt},
//             stale_state: {after_s: 2}}
void ReadFailsafes(const YAML::Node& node, const std::string& path, MissionSpec& mission, Lines& lines, Errors& errors) {
  if (!node.IsDefined()) return;
  if (!node.IsMap()) {
    errors.push_back({path, "expected a map of lost_shore | stale_contacts | stale_state: {after_s, action, phase, "
                            "resume}" + config::LineOf(node)});
    return;
  }
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    const std::string sub = path + "." + name;
    lines.Note(sub, kv.first);
    auto trigger = ParseFailsafeTrigger(name);
    if (!trigger) {
      errors.push_back({sub, "unknown failsafe '" + name + "' (expected lost_shore, stale_contacts or stale_state)" +
                                 config::LineOf(kv.first)});
      continue;
    }
    MapReader r(kv.second, sub, errors);
    Failsafe f;
    f.trigger = *trigger;
    f.after_s = r.Number("after_s", config::Need::kRequired).value_or(0);
    f.phase = r.String("phase", "");
    const std::string action = r.String("action", f.phase.empty() ? "halt" : "phase");
    if (auto a = ParseFailsafeAction(action)) f.action = *a;
    else r.Fail("action", "expected continue, halt or phase, got '" + action + "'");
    f.resume = r.Bool("resume", true);
    r.Finish();
    mission.failsafes.push_back(f);
  }
}

}  // namespace

Result<MissionSpec> ParseMission(const YAML::Node& node, const std::string& where, Checks checks) {
  Errors errors;
  Lines lines;
  MissionSpec mission;
  MapReader top(node, where, errors);
  mission.name = top.String("name", "");
  const YAML::Node phases = top.Node("phases");
  ReadFailsafes(top.Node("failsafes"), top.PathOf("failsafes"), mission, lines, errors);
  top.Finish();
  const std::string phases_path = top.PathOf("phases");
  if (top.ok() && !phases.IsDefined()) {
    errors.push_back({phases_path, "missing (a list of one or more phases)"});
  } else if (top.ok() && !phases.IsSequence()) {
    errors.push_back({phases_path, "expected a list of one or more phases" + config::LineOf(phases)});
  } else if (top.ok()) {
    for (std::size_t i = 0; i < phases.size(); ++i) {
      mission.phases.push_back(ReadPhase(phases[i], Index(phases_path, i), lines, errors));
    }
  }
  if (errors.empty() && checks == Checks::kChecked) {
    // The checks a boat makes on receipt, with the file's lines where they are known.
    for (auto e : ValidateMission(mission)) {
      e.where = where.empty() ? e.where : where + "." + e.where;
      e.message += lines.Of(e.where);
      errors.push_back(std::move(e));
    }
  }
  if (!errors.empty()) return errors;
  return mission;
}

Result<MissionSpec> ParseMissionFile(const std::string& path, Checks checks) {
  Errors errors;
  auto node = config::LoadFile(path, errors);
  if (!node) return errors;
  Result<MissionSpec> m = ParseMission(*node, "", checks);
  if (m.ok()) return m;
  Errors out = m.errors();
  InFile(out, path);
  return out;
}

}  // namespace vfleet::mission
