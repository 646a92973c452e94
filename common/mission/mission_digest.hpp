#pragma once
// A fingerprint of a mission's content (64-bit FNV-1a over its fields, numbers by their bits):
// two specs that differ in anything a boat acts on differ in it, with overwhelming likelihood.
// A boat reports it with its status; a restarted shore station compares it with the scenario's
// mission to tell "the boat already runs this" from "the boat runs something else".

#include <cstdint>

#include "common/mission/mission_spec.hpp"

namespace vfleet::mission {

std::uint64_t MissionDigest(const MissionSpec& mission);

}  // namespace vfleet::mission
