#pragma once
// Low-level controller parameters set by name, as `vfleet-boat --controller NAME=VALUE` gives
// them: the way to try a change of tuning on a recorded run (vfleet-boat --replay) or at sea.
// Angles are in degrees here, radians in the parameter structs.

#include <string>
#include <vector>

#include "common/core/result.hpp"
#include "common/vehicle/vessel.hpp"

namespace vfleet::vehicle {

// Sets `name` of the setup's controller (its kind's names only; the value must be finite and
// in the parameter's range). An error names the parameter and what is allowed.
Result<bool> SetControllerParameter(BoatSetup& setup, const std::string& name, double value);

// "heading_gain, yaw_rate_gain, ..." for a kind: what --help and errors list.
std::vector<std::string> ControllerParameterNames(VesselKind kind);

}  // namespace vfleet::vehicle
