#include "common/mission/mission_yaml.hpp"

#include "common/config/yaml_reader.hpp"
#include "common/field/yaml_codec.hpp"
#include "common/mission/validate_mission.hpp"
#include "common/msgs/field_tree.hpp"

namespace vfleet::mission {
namespace {

using config::MapReader;

std::string Index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::vector<msgs::Point2> ToWire(const std::vector<Eigen::Vector2d>& points) {
  std::vector<msgs::Point2> out;
  for (const auto& p : points) out.push_back({p.x(), p.y()});
  return out;
}

void ReadPolygon(MapReader& r, msgs::Transition& t) {
  if (auto poly = r.Points("polygon", config::Need::kRequired)) {
    if (poly->size() < 3 || poly->size() > msgs::kMaxPolygon) {
      r.Fail("polygon", "needs 3 to " + std::to_string(msgs::kMaxPolygon) + " vertices, got " + std::to_string(poly->size()));
    }
    t.polygon = ToWire(*poly);
  }
}

void ReadCondition(const YAML::Node& node, const std::string& path, msgs::Transition& t, Errors& errors) {
  if (!node.IsMap() || node.size() != 1) {
    errors.push_back({path, "expected one condition: within, contact_in_polygon, outside_polygon_by, "
                            "time_in_phase_s or operator" + config::LineOf(node)});
    return;
  }
  const std::string kind = node.begin()->first.Scalar();
  const YAML::Node body = node.begin()->second;
  const std::string sub = path + "." + kind;
  if (kind == "within") {
    t.condition = msgs::ConditionKind::kWithinRadius;
    MapReader r(body, sub, errors);
    t.x = r.Number("x", config::Need::kRequired).value_or(0);
    t.y = r.Number("y", config::Need::kRequired).value_or(0);
    t.radius_m = r.Number("radius_m", config::Need::kRequired).value_or(0);
    if (r.ok() && !(t.radius_m > 0)) r.Fail("radius_m", "must be > 0");
    r.Finish();
  } else if (kind == "contact_in_polygon") {
    t.condition = msgs::ConditionKind::kContactInPolygon;
    MapReader r(body, sub, errors);
    t.contact_id = r.String("contact", "");
    ReadPolygon(r, t);
    r.Finish();
  } else if (kind == "outside_polygon_by") {
    t.condition = msgs::ConditionKind::kOutsidePolygonBy;
    MapReader r(body, sub, errors);
    ReadPolygon(r, t);
    t.distance_m = r.Number("distance_m", config::Need::kRequired).value_or(0);
    if (r.ok() && t.distance_m < 0) r.Fail("distance_m", "must be >= 0");
    r.Finish();
  } else if (kind == "time_in_phase_s") {
    t.condition = msgs::ConditionKind::kTimeInPhase;
    if (!config::ReadFiniteNumber(body, t.seconds) || t.seconds < 0) {
      errors.push_back({sub, "expected a number of seconds >= 0" + config::LineOf(body)});
    }
  } else if (kind == "operator") {
    t.condition = msgs::ConditionKind::kOperatorCommand;
    if (!body.IsScalar() || body.Scalar().empty()) {
      errors.push_back({sub, "expected the operator command's name" + config::LineOf(body)});
    } else {
      t.command = body.Scalar();
    }
  } else {
    errors.push_back({sub, "unknown condition '" + kind + "' (expected within, contact_in_polygon, "
                           "outside_polygon_by, time_in_phase_s or operator)" + config::LineOf(node)});
  }
}

void ReadBindings(const YAML::Node& node, const std::string& path, msgs::Phase& phase,
                  std::vector<msgs::Binding>& named, Errors& errors) {
  if (!node.IsDefined()) return;
  if (!node.IsMap()) {
    errors.push_back({path, "expected a map of name: {course_of|bearing_to|x_of|y_of: CONTACT}" + config::LineOf(node)});
    return;
  }
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    const std::string sub = path + "." + name;
    MapReader r(kv.second, sub, errors);
    msgs::Binding b;
    b.name = name;
    int kinds = 0;
    const std::pair<const char*, msgs::BindingKind> options[] = {
        {"course_of", msgs::BindingKind::kContactCourseDeg},
        {"bearing_to", msgs::BindingKind::kBearingToContactDeg},
        {"x_of", msgs::BindingKind::kContactX},
        {"y_of", msgs::BindingKind::kContactY}};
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
  (void)phase;
}

}  // namespace

Result<msgs::Mission> ParseMission(const YAML::Node& node, const std::string& where, Checks checks) {
  Errors errors;
  msgs::Mission mission;
  MapReader top(node, where, errors);
  mission.name = top.String("name", "");
  if (mission.name.size() > msgs::kMaxNameLength) top.Fail("name", "longer than " + std::to_string(msgs::kMaxNameLength) + " characters");
  const YAML::Node phases = top.Node("phases");
  top.Finish();
  const std::string phases_path = top.PathOf("phases");
  if (top.ok() && (!phases.IsSequence() || phases.size() == 0)) {
    errors.push_back({phases_path, "expected a list of one or more phases"});
  } else if (top.ok() && phases.size() > msgs::kMaxPhases) {
    errors.push_back({phases_path, "more than " + std::to_string(msgs::kMaxPhases) + " phases"});
  } else if (top.ok()) {
    for (std::size_t i = 0; i < phases.size(); ++i) {
      const std::string path = Index(phases_path, i);
      MapReader r(phases[i], path, errors);
      msgs::Phase phase;
      phase.name = r.String("name", config::Need::kRequired).value_or("");
      if (phase.name.size() > msgs::kMaxNameLength) r.Fail("name", "longer than " + std::to_string(msgs::kMaxNameLength) + " characters");
      phase.stop_motor = r.Bool("stop_motor", false);
      std::vector<msgs::Binding> named;
      ReadBindings(r.Node("bind"), r.PathOf("bind"), phase, named, errors);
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
          phase.field = msgs::ToWire(parsed->spec);
          for (const auto& ref : parsed->refs) {
            for (const auto& b : named) {
              if (b.name != ref.variable) continue;
              msgs::Binding bound = b;
              bound.node = static_cast<std::uint16_t>(ref.node);
              bound.param = ref.param;
              phase.bindings.push_back(bound);
            }
          }
        }
      }
      const YAML::Node transitions = r.Node("transitions");
      if (transitions.IsDefined()) {
        if (!transitions.IsSequence()) {
          r.Fail("transitions", "expected a list");
        } else if (transitions.size() > msgs::kMaxTransitions) {
          r.Fail("transitions", "more than " + std::to_string(msgs::kMaxTransitions));
        } else {
          for (std::size_t j = 0; j < transitions.size(); ++j) {
            const std::string tpath = Index(r.PathOf("transitions"), j);
            MapReader tr(transitions[j], tpath, errors);
            msgs::Transition t;
            const YAML::Node when = tr.Node("when");
            if (!when.IsDefined()) {
              if (tr.ok()) tr.Fail("when", "missing (the condition)");
            } else {
              ReadCondition(when, tr.PathOf("when"), t, errors);
            }
            t.target_phase = tr.String("goto", "");
            t.stop_motor = tr.Bool("stop_motor", false);
            if (tr.ok() && t.target_phase.empty() && !t.stop_motor) {
              errors.push_back({tpath, "does nothing: give it 'goto: PHASE' or 'stop_motor: true'"});
            }
            tr.Finish();
            phase.transitions.push_back(std::move(t));
          }
        }
      }
      r.Finish();
      mission.phases.push_back(std::move(phase));
    }
  }
  if (errors.empty() && checks == Checks::kChecked) {
    // The checks a boat makes on the wire form: unique names, existing targets, bounds.
    for (auto e : ValidateMission(mission)) {
      e.where = where.empty() ? e.where : where + "." + e.where;
      errors.push_back(std::move(e));
    }
  }
  if (!errors.empty()) return errors;
  return mission;
}

Result<msgs::Mission> ParseMissionFile(const std::string& path, Checks checks) {
  Errors errors;
  auto node = config::LoadFile(path, errors);
  if (!node) return errors;
  Result<msgs::Mission> m = ParseMission(*node, "", checks);
  if (m.ok()) return m;
  Errors out = m.errors();
  for (auto& e : out) e.where = path + ": " + e.where;
  return out;
}

}  // namespace vfleet::mission
