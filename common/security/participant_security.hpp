#pragma once
// What a secure participant loads: its role's identity, the CA and the governance, checked
// before the middleware sees them (the middleware's own errors do not say what is wrong).

#include <string>

#include "common/core/result.hpp"

namespace vfleet::security {

struct ParticipantSecurity {
  std::string role;
  std::string ca_certificate, certificate, private_key, governance, permissions;  // absolute paths
};

// `dir` a keystore made by vfleet-keys, `role` the participant's (shore, physics, ais, launch,
// boat-ID). Errors name the file and what is wrong with it.
Result<ParticipantSecurity> PrepareParticipantSecurity(const std::string& dir, const std::string& role);

}  // namespace vfleet::security
