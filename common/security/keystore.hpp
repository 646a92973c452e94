#pragma once
// A fleet's keystore (made by vfleet-keys): one CA, the governance document, and one identity
// per process role, each its certificate, private key and signed permissions.
//
//   DIR/ca_cert.pem                      identity and permissions CA
//   DIR/private/ca_key.pem               the CA's key: only vfleet-keys needs it (keep it off boats)
//   DIR/governance.xml, governance.p7s   the domain rules, signed by the CA
//   DIR/identities/ROLE/cert.pem         ROLE: shore, physics, ais, launch, boat-ID; its subject
//                                        an opaque CN (the handshake sends certificates in the
//                                        clear: no boat id goes on the wire)
//   DIR/identities/ROLE/key.pem
//   DIR/identities/ROLE/permissions.xml, permissions.p7s
//   DIR/revoked.txt                      roles revoked (one per line), refused by every check
//
// CheckIdentity says in words what the middleware would only refuse with a generic error:
// a missing file, an expired or not yet valid certificate (with the file and the date), a
// certificate of another CA, a key that is not the certificate's, a permissions document that
// is not the CA's or has no grant for the certificate's subject, a revoked role.

#include <ctime>
#include <string>
#include <string_view>
#include <vector>

#include "common/core/result.hpp"

namespace vfleet::security {

struct IdentityFiles {
  std::string dir, certificate, private_key, permissions_xml, permissions;
};

class Keystore {
 public:
  explicit Keystore(std::string dir);  // made absolute: the middleware wants absolute file URIs
  const std::string& dir() const noexcept { return dir_; }
  std::string ca_certificate() const { return dir_ + "/ca_cert.pem"; }
  std::string ca_key() const { return dir_ + "/private/ca_key.pem"; }
  std::string governance_xml() const { return dir_ + "/governance.xml"; }
  std::string governance() const { return dir_ + "/governance.p7s"; }
  std::string revoked_list() const { return dir_ + "/revoked.txt"; }
  IdentityFiles Identity(std::string_view role) const;
  // The roles that have an identity directory, sorted.
  std::vector<std::string> Roles() const;
  std::vector<std::string> Revoked() const;

 private:
  std::string dir_;
};

struct IdentityReport {
  std::string role;
  std::string subject;
  std::string not_before, not_after;  // "2026-12-18 08:00:00 UTC"
  double days_left = 0;
};

// Everything a participant of `role` needs, checked as of `now`.
Result<IdentityReport> CheckIdentity(const Keystore& keystore, std::string_view role, std::time_t now);
// The CA certificate and the governance document (signed by it).
Errors CheckGovernance(const Keystore& keystore, std::time_t now);

}  // namespace vfleet::security
