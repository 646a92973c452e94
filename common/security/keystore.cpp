#include "common/security/keystore.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

namespace vfleet::security {
namespace {

namespace fs = std::filesystem;

template <typename T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const noexcept { Free(p); }
};
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using BioPtr = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;

std::string OpenSslError() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "no detail";
  char buf[256];
  ERR_error_string_n(code, buf, sizeof buf);
  return buf;
}

BioPtr OpenFile(const std::string& path) { return BioPtr(BIO_new_file(path.c_str(), "r")); }

// Why `path` cannot be read as a file ("missing", a loop of symbolic links, a folder), or none.
// The error_code forms throughout: a keystore is input, and a bad one is an error, not a crash.
std::optional<std::string> NotAFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return std::string("missing");
  if (ec) return "cannot be examined: " + ec.message();
  if (!fs::is_regular_file(st)) return std::string("is not a file");
  return std::nullopt;
}

bool IsFolder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

Result<X509Ptr> ReadCertificate(const std::string& path) {
  if (auto why = NotAFile(path)) return Error{path, *why};
  BioPtr in = OpenFile(path);
  if (!in) return Error{path, "cannot be read"};
  X509Ptr cert(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!cert) return Error{path, "not a PEM certificate (" + OpenSslError() + ")"};
  return cert;
}

std::string TimeText(const ASN1_TIME* t) {
  std::tm tm{};
  if (ASN1_TIME_to_tm(t, &tm) != 1) return "an unreadable date";
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

std::string SubjectText(X509* cert) {
  BioPtr out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// The certificate's dates against `now`, and its issuer against the CA.
Errors CheckCertificate(const std::string& path, X509* cert, X509* ca, std::time_t now) {
  Errors errors;
  std::time_t at = now;
  if (X509_cmp_time(X509_get0_notBefore(cert), &at) > 0) {
    errors.push_back({path, "not valid before " + TimeText(X509_get0_notBefore(cert))});
  }
  if (X509_cmp_time(X509_get0_notAfter(cert), &at) < 0) {
    errors.push_back({path, "expired on " + TimeText(X509_get0_notAfter(cert))});
  }
  if (ca != nullptr) {
    EVP_PKEY* ca_key = X509_get0_pubkey(ca);
    if (ca_key == nullptr || X509_verify(cert, ca_key) != 1) {
      ERR_clear_error();
      errors.push_back({path, "not signed by this keystore's CA (" + SubjectText(ca) +
                                  "): it belongs to another keystore"});
    }
  }
  return errors;
}

// The content of an S/MIME document signed by the CA, or why not.
Result<std::string> VerifiedContent(const std::string& path, X509* ca) {
  if (auto why = NotAFile(path)) return Error{path, *why};
  BioPtr in = OpenFile(path);
  if (!in) return Error{path, "cannot be read"};
  BIO* content_raw = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(in.get(), &content_raw));
  BioPtr content(content_raw);
  if (!p7) return Error{path, "not an S/MIME signed document (" + OpenSslError() + ")"};
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
    return Error{path, "its signature does not verify against this keystore's CA (" + OpenSslError() + ")"};
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string Between(const std::string& text, const std::string& open, const std::string& close, std::size_t from) {
  const auto a = text.find(open, from);
  if (a == std::string::npos) return {};
  const auto b = text.find(close, a + open.size());
  return b == std::string::npos ? std::string() : text.substr(a + open.size(), b - a - open.size());
}

}  // namespace

Keystore::Keystore(std::string dir) {
  std::error_code ec;
  const fs::path abs = fs::absolute(fs::path(dir), ec);
  dir_ = ec ? dir : abs.lexically_normal().string();
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
}

IdentityFiles Keystore::Identity(std::string_view role) const {
  const std::string d = dir_ + "/identities/" + std::string(role);
  return {d, d + "/cert.pem", d + "/key.pem", d + "/permissions.xml", d + "/permissions.p7s"};
}

std::vector<std::string> Keystore::Roles() const {
  std::vector<std::string> roles;
  std::error_code ec;
  for (fs::directory_iterator it(dir_ + "/identities", ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    if (it->is_directory(type_ec)) roles.push_back(it->path().filename().string());
  }
  std::sort(roles.begin(), roles.end());
  return roles;
}

std::vector<std::string> Keystore::Revoked() const {
  std::vector<std::string> out;
  std::ifstream in(revoked_list());
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') out.push_back(line);
  }
  return out;
}

Errors CheckGovernance(const Keystore& keystore, std::time_t now) {
  auto ca = ReadCertificate(keystore.ca_certificate());
  if (!ca) return ca.errors();
  Errors errors = CheckCertificate(keystore.ca_certificate(), ca->get(), nullptr, now);
  auto governance = VerifiedContent(keystore.governance(), ca->get());
  if (!governance) {
    for (const auto& e : governance.errors()) errors.push_back(e);
  } else if (governance->find("<allow_unauthenticated_participants>false") == std::string::npos) {
    errors.push_back({keystore.governance(), "admits unauthenticated participants"});
  }
  return errors;
}

Result<IdentityReport> CheckIdentity(const Keystore& keystore, std::string_view role, std::time_t now) {
  const IdentityFiles files = keystore.Identity(role);
  const std::string who = std::string(role);
  const auto revoked = keystore.Revoked();
  if (!IsFolder(keystore.dir())) {
    return Error{keystore.dir(), "no keystore here (vfleet-keys init makes one)"};
  }
  if (std::find(revoked.begin(), revoked.end(), who) != revoked.end()) {
    return Error{files.dir, "'" + who + "' was revoked (" + keystore.revoked_list() + ")"};
  }
  if (!IsFolder(files.dir)) {
    return Error{files.dir, "no identity for '" + who + "' in this keystore (vfleet-keys init or add-boat makes one)"};
  }
  Errors errors = CheckGovernance(keystore, now);
  auto ca = ReadCertificate(keystore.ca_certificate());
  auto cert = ReadCertificate(files.certificate);
  if (!ca || !cert) {
    if (!cert) errors.insert(errors.end(), cert.errors().begin(), cert.errors().end());
    return errors;
  }
  for (const auto& e : CheckCertificate(files.certificate, cert->get(), ca->get(), now)) errors.push_back(e);
  IdentityReport report;
  report.role = who;
  report.subject = SubjectText(cert->get());
  report.not_before = TimeText(X509_get0_notBefore(cert->get()));
  report.not_after = TimeText(X509_get0_notAfter(cert->get()));
  int days = 0, seconds = 0;
  std::tm now_tm{};
  gmtime_r(&now, &now_tm);
  ASN1_TIME* now_asn1 = ASN1_TIME_set(nullptr, now);
  if (ASN1_TIME_diff(&days, &seconds, now_asn1, X509_get0_notAfter(cert->get())) == 1) {
    report.days_left = days + seconds / 86400.0;
  }
  ASN1_TIME_free(now_asn1);

  if (auto why = NotAFile(files.private_key)) {
    errors.push_back({files.private_key, *why});
  } else {
    BioPtr in = OpenFile(files.private_key);
    KeyPtr key(in ? PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr) : nullptr);
    if (!key) {
      errors.push_back({files.private_key, "not a PEM private key (" + OpenSslError() + ")"});
    } else if (X509_check_private_key(cert->get(), key.get()) != 1) {
      ERR_clear_error();
      errors.push_back({files.private_key, "is not the key of " + files.certificate});
    }
  }

  auto permissions = VerifiedContent(files.permissions, ca->get());
  if (!permissions) {
    errors.insert(errors.end(), permissions.errors().begin(), permissions.errors().end());
  } else {
    const std::string subject = Between(*permissions, "<subject_name>", "</subject_name>", 0);
    if (subject != report.subject) {
      errors.push_back({files.permissions, subject.empty() ? "has no grant" : "grants '" + subject + "', not '" +
                                                                                  report.subject + "'"});
    }
    const std::string not_after = Between(*permissions, "<not_after>", "</not_after>", 0);
    std::tm tm{};
    if (not_after.empty() || !strptime(not_after.c_str(), "%Y-%m-%dT%H:%M:%S", &tm)) {
      errors.push_back({files.permissions, "its grant has no readable validity"});
    } else if (timegm(&tm) < now) {
      errors.push_back({files.permissions, "its grant expired on " + not_after + " UTC"});
    }
  }
  if (!errors.empty()) return errors;
  return report;
}

}  // namespace vfleet::security
