#include "common/security/participant_security.hpp"

#include <ctime>

#include "common/security/keystore.hpp"
#include "common/security/roles.hpp"

namespace vfleet::security {

Result<ParticipantSecurity> PrepareParticipantSecurity(const std::string& dir, const std::string& role) {
  if (auto grant = GrantOf(role); !grant) return grant.errors();
  const Keystore keystore(dir);
  auto report = CheckIdentity(keystore, role, std::time(nullptr));
  if (!report) return report.errors();
  const IdentityFiles files = keystore.Identity(role);
  return ParticipantSecurity{role, keystore.ca_certificate(), files.certificate, files.private_key,
                             keystore.governance(), files.permissions};
}

}  // namespace vfleet::security
