#pragma once
// The XML documents of a vfleet keystore, before the CA signs them: the governance (every domain
// vfleet uses: authentication required, unauthenticated participants refused, discovery,
// liveliness and data encrypted and signed, access control on every topic) and one permissions
// document per role, its grant the role's topics (common/security/roles.hpp).

#include <string>

#include "common/security/roles.hpp"

namespace vfleet::keys {

std::string GovernanceXml();
// `subject` the certificate's in RFC 2253 order; `not_before`, `not_after` as
// "YYYY-MM-DDTHH:MM:SS" (UTC).
std::string PermissionsXml(const std::string& subject, const security::Grant& grant, const std::string& not_before,
                           const std::string& not_after);

}  // namespace vfleet::keys
