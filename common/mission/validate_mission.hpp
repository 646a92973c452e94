#pragma once
// The one set of checks on a mission (mission_spec.hpp), run by the shore before it sends one and
// by the boat on receipt (the wire is untrusted): counts and lengths within the wire's bounds,
// unique phase names, transitions aiming at existing phases and doing something, polygons of 3
// or more vertices, finite numbers in range, every field tree valid, every binding aimed at a
// real parameter. Paths read like the mission file: "phases[1].transitions[0].goto".

#include <vector>

#include "common/core/error.hpp"
#include "common/core/result.hpp"
#include "common/field/field.hpp"
#include "common/mission/mission_spec.hpp"

namespace vfleet::mission {

Errors ValidateMission(const MissionSpec& mission);

// ValidateMission, keeping what the checks built: each phase's tree compiled as it stands (with
// the placeholders its bindings replace at the phase's start), in phase order. What the
// controller runs; field::Validate runs once per phase, inside field::Compile.
Result<std::vector<field::Field>> CompileMission(const MissionSpec& mission);

// "within", "contact_in_polygon", ...: the condition's key in a mission file.
std::string_view ConditionName(ConditionKind kind) noexcept;

}  // namespace vfleet::mission
