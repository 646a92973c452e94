#pragma once
// Makes and changes a keystore (common/security/keystore.hpp) with Debian's openssl command:
// EC P-256 keys, certificates issued by the keystore's CA, documents signed by it (S/MIME).

#include <ctime>
#include <string>

#include "common/core/result.hpp"
#include "common/security/keystore.hpp"

namespace vfleet::keys {

struct Validity {
  std::time_t from = 0, to = 0;
};

// A new CA (valid for `ca`), the governance, signed. The keystore's folder must hold no CA yet.
Result<bool> CreateAuthority(const security::Keystore& keystore, Validity ca);
// A role's key, certificate and signed permissions (replacing any it had).
Result<bool> IssueIdentity(const security::Keystore& keystore, const std::string& role, Validity validity);
// Removes a role's identity and lists it in revoked.txt.
Result<bool> RevokeIdentity(const security::Keystore& keystore, const std::string& role);

// "2026-12-18T08:00:00" (UTC), as permissions write dates.
std::string XmlDate(std::time_t t);

}  // namespace vfleet::keys
