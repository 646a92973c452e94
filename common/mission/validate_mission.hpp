#pragma once
// The one set of checks on a mission (mission_spec.hpp), run by the shore before it sends one and
// by the boat on receipt (the wire is untrusted): counts and lengths within the wire's bounds,
// unique phase names, transitions aiming at existing phases and doing something, polygons of 3
// or more vertices, finite numbers in range, every field tree valid, every binding aimed at a
// real parameter. Paths read like the mission file: "phases[1].transitions[0].goto".

#include <optional>
#include <string_view>
#include <vector>

#include "common/core/error.hpp"
#include "common/core/result.hpp"
#include "common/field/field.hpp"
#include "common/mission/mission_spec.hpp"

namespace vfleet::mission {

Errors ValidateMission(const MissionSpec& mission);

// The rule for every name of a mission (phases, contacts, bindings, operator commands): at most
// kMaxNameLength characters, none of them a control character. A problem goes to `out` at `path`.
void CheckName(const std::string& name, const std::string& path, Errors& out);

// ValidateMission, keeping what the checks built: each phase's tree compiled as it stands (with
// the placeholders its bindings replace at the phase's start), in phase order. What the
// controller runs; field::Validate runs once per phase, inside field::Compile.
Result<std::vector<field::Field>> CompileMission(const MissionSpec& mission);

// "within", "contact_in_polygon", ...: the condition's key in a mission file.
std::string_view ConditionName(ConditionKind kind) noexcept;

// "lost_shore", "stale_contacts", "stale_state" and "continue", "halt", "phase": as in a file.
std::string_view FailsafeName(FailsafeTrigger trigger) noexcept;
std::optional<FailsafeTrigger> ParseFailsafeTrigger(std::string_view name) noexcept;
std::string_view FailsafeActionName(FailsafeAction action) noexcept;
std::optional<FailsafeAction> ParseFailsafeAction(std::string_view name) noexcept;

// The failsafes a boat applies: the mission's, and for every trigger it does not name the
// default (docs/conventions.md, "Mission files"): a lost shore is reported and the mission goes
// on (the autonomy is on the boat); contacts 5 s stale halt the boat until they are back; no
// state for 3 s lets go of the helm (motor stopped, sheet eased) until it is back.
std::vector<Failsafe> EffectiveFailsafes(const MissionSpec& mission);

}  // namespace vfleet::mission
