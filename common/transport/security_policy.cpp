#include "common/transport/security_policy.hpp"

#include "common/security/roles.hpp"

namespace vfleet::transport {

Result<std::optional<security::ParticipantSecurity>> SecurityFor(const BusOptions& options, bool beyond_loopback,
                                                                  const std::string& profile_path) {
  if (options.security_dir.empty()) {
    if (beyond_loopback && !options.allow_insecure) {
      return Error{profile_path, "a LAN profile without DDS Security: give --security DIR (a keystore made by "
                                 "vfleet-keys), or --insecure to send the fleet's traffic in the clear on purpose"};
    }
    return std::optional<security::ParticipantSecurity>{};
  }
  if (options.domain_id > security::kMaxSecureDomain) {
    return Error{"BusOptions.domain_id", "domain " + std::to_string(options.domain_id) + ": a secure fleet runs on "
                                         "domains 0.." + std::to_string(security::kMaxSecureDomain) +
                                         " (the keystore's governance and permissions name those)"};
  }
  const std::string role = options.identity.empty() ? options.participant_name : options.identity;
  auto prepared = security::PrepareParticipantSecurity(options.security_dir, role);
  if (!prepared) return prepared.errors();
  return std::optional<security::ParticipantSecurity>(std::move(prepared).value());
}

std::string AnnouncedName(const BusOptions& options, bool secure) {
  return secure ? std::string("vfleet") : options.participant_name;
}

std::string PermissionHint(const std::string& role, const std::string& topic, std::string_view partition,
                           bool publish) {
  if (role.empty()) return {};
  auto grant = security::GrantOf(role);
  const std::string where = partition.empty() ? "'" + topic + "'" : "'" + topic + "' in partition '" +
                                                                         std::string(partition) + "'";
  if (grant && grant->Allows(topic, partition, publish)) {
    return "; role '" + role + "' is granted " + where + ": check the keystore (vfleet-keys check)";
  }
  return "; role '" + role + "' may not " + (publish ? "publish " : "subscribe to ") + where +
         " (its permissions, signed in the keystore)";
}

std::string DescribeSecurity(const std::optional<security::ParticipantSecurity>& security) {
  if (!security) return "no DDS Security";
  return "DDS Security as role '" + security->role + "' (" + security->certificate + ")";
}

}  // namespace vfleet::transport
