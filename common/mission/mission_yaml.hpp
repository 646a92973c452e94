#pragma once
// The mission file (deploy/missions/; the format: docs/conventions.md, "Mission files"):
// named phases, each a field tree with its transitions.
//
//   name: patrol-and-leave
//   phases:
//     - name: patrol
//       field: {add: [{repel_contacts: {k: 100, range_m: 150}}, ...]}
//       transitions:
//         - when: {contact_in_polygon: {contact: zodiac, polygon: [[-100,-100], [100,-100], ...]}}
//           goto: leave
//     - name: leave
//       bind: {escape_deg: {course_of: zodiac, offset_deg: 90}}   # computed at phase start
//       field: {rotate: {deg: $escape_deg, of: {add: [attract_line, go_x]}}}
//       transitions:
//         - when: {outside_polygon_by: {polygon: [...], distance_m: 100}}
//           stop_motor: true
//
//   failsafes:                                  # optional; the defaults: EffectiveFailsafes
//     lost_shore: {after_s: 30, phase: hold}    # any phase of the mission (resume: true)
//     stale_contacts: {after_s: 5, action: halt, resume: true}
//     stale_state: {after_s: 2}                 # halt: motor stopped, sheet eased
//
// Conditions: within {x, y, radius_m} | contact_in_polygon {polygon, contact?} |
// outside_polygon_by {polygon, distance_m} | time_in_phase_s N | operator NAME.
// Bindings: course_of ID | bearing_to ID | x_of ID | y_of ID, each with optional offset_deg
// (an offset in metres for x_of / y_of).
//
// Parsing reads the text into a MissionSpec (types, keys, field trees); what the values mean is
// checked by ValidateMission (validate_mission.hpp), the same checks a boat makes on receipt.

#include <string>

#include <yaml-cpp/yaml.h>

#include "common/core/result.hpp"
#include "common/mission/mission_spec.hpp"

namespace vfleet::mission {

// `where` prefixes error paths (e.g. "boats[2].mission"); errors carry the line they concern
// where it is known.
//
// kChecked also runs ValidateMission, so that a mission file that parses is one a boat accepts.
// kStructureOnly skips it: only for testing a boat's own checks (`vfleet-shore push --unchecked`).
enum class Checks { kChecked, kStructureOnly };
Result<MissionSpec> ParseMission(const YAML::Node& node, const std::string& where, Checks checks = Checks::kChecked);
Result<MissionSpec> ParseMissionFile(const std::string& path, Checks checks = Checks::kChecked);

}  // namespace vfleet::mission
