#pragma once
// Checks a mission as it comes over the wire (untrusted): counts and lengths within the wire
// bounds, unique phase names, transitions aiming at existing phases, polygons of 3 or more
// vertices, finite numbers, every field tree valid, every binding aimed at a real parameter.
// Paths read like the mission file: "phases[1].transitions[0].goto".

#include "common/core/error.hpp"
#include "common/msgs/messages.hpp"

namespace vfleet::mission {

Errors ValidateMission(const msgs::Mission& mission);

}  // namespace vfleet::mission
