#pragma once
// When a participant must be secure, and with what: the one decision both DDS backends take
// before they create a participant. Loopback may run in the clear; traffic beyond it needs a
// keystore unless BusOptions::allow_insecure says it is meant to be plain.

#include <optional>
#include <string>

#include "common/core/result.hpp"
#include "common/security/participant_security.hpp"
#include "common/transport/bus.hpp"

namespace vfleet::transport {

// nullopt: a plain participant. `beyond_loopback`: the verified profile reaches past 127.0.0.1;
// `profile_path` names the profile in errors.
Result<std::optional<security::ParticipantSecurity>> SecurityFor(const BusOptions& options, bool beyond_loopback,
                                                                  const std::string& profile_path);

// The name a participant announces. Participant discovery (SPDP) goes out in the clear even on a
// secure domain, so a secure participant announces no role, no boat id: "vfleet".
std::string AnnouncedName(const BusOptions& options, bool secure);

// For an endpoint the middleware would not create: "" on a plain participant, else the likely
// reason, e.g. "; role 'boat-m2' may not publish 'vf_mission' (its permissions, vfleet-keys)".
std::string PermissionHint(const std::string& role, const std::string& topic, std::string_view partition,
                           bool publish);

// "DDS Security as role 'shore' (keystore /abs/dir) [verified]", or "no DDS Security".
std::string DescribeSecurity(const std::optional<security::ParticipantSecurity>& security);

}  // namespace vfleet::transport
