#include "services/keys/keystore_maker.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/security/roles.hpp"
#include "services/keys/documents.hpp"

extern char** environ;

namespace vfleet::keys {
namespace {

namespace fs = std::filesystem;

std::string UtcText(std::time_t t, const char* format) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

// As `openssl ca -startdate` takes it.
std::string OpenSslDate(std::time_t t) { return UtcText(t, "%Y%m%d%H%M%SZ"); }

// Runs `openssl ARGS...`; its error output is the error.
Result<bool> OpenSsl(const std::vector<std::string>& args, const std::string& what) {
  std::error_code ec;
  fs::path tmp = fs::temp_directory_path(ec);
  if (ec) tmp = "/tmp";  // $TMPDIR names no folder
  const std::string err_path = tmp / ("vfleet-keys-" + std::to_string(::getpid()) + ".err");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<std::string> argv_text = {"openssl"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "openssl", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return Error{what, "cannot run openssl (apt-get install openssl): " + std::string(strerror(rc))};
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::ifstream in(err_path);
  std::stringstream err;
  err << in.rdbuf();
  fs::remove(err_path, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string text = err.str();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return Error{what, "openssl " + args[0] + " failed: " + text};
  }
  return true;
}

Result<bool> WriteFile(const std::string& path, const std::string& text, fs::perms perms) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  out.close();
  if (!out) return Error{path, "cannot be written"};
  std::error_code ec;
  fs::permissions(path, perms, ec);
  return true;
}

Result<bool> Sign(const security::Keystore& k, const std::string& in, const std::string& out) {
  return OpenSsl({"smime", "-sign", "-in", in, "-text", "-out", out, "-signer", k.ca_certificate(), "-inkey",
                  k.ca_key()},
                 out);
}

// The CA's little database for `openssl ca` (it alone sets arbitrary start dates).
std::string CaConfig(const std::string& db) {
  return "[ca]\ndefault_ca = vfleet\n[vfleet]\ndatabase = " + db + "/index.txt\nnew_certs_dir = " + db +
         "\nserial = " + db + "/serial\ndefault_md = sha256\npolicy = names\nunique_subject = no\n"
         "copy_extensions = none\n[names]\norganizationName = supplied\ncommonName = supplied\n";
}

// "vf-" and 16 random hex digits: a certificate's common name that says nothing of its role.
std::string OpaqueName() {
  std::random_device device;
  char buf[32];
  std::snprintf(buf, sizeof buf, "vf-%08x%08x", device(), device());
  return buf;
}

}  // namespace

std::string XmlDate(std::time_t t) { return UtcText(t, "%Y-%m-%dT%H:%M:%S"); }

Result<bool> CreateAuthority(const security::Keystore& k, Validity ca) {
  std::error_code ec;
  // Anything by that name (a broken or looping link too) is a keystore not to overwrite.
  if (fs::symlink_status(k.ca_certificate(), ec).type() != fs::file_type::not_found) {
    return Error{k.ca_certificate(), "exists: this folder already holds a keystore (add-boat adds to it)"};
  }
  fs::create_directories(k.dir() + "/private/db", ec);
  fs::create_directories(k.dir() + "/identities", ec);
  if (ec) return Error{k.dir(), "cannot be created: " + ec.message()};
  fs::permissions(k.dir() + "/private", fs::perms::owner_all, ec);
  const std::string db = k.dir() + "/private/db";
  if (auto w = WriteFile(db + "/index.txt", "", fs::perms::owner_read | fs::perms::owner_write); !w) return w;
  if (auto w = WriteFile(db + "/serial", "1000\n", fs::perms::owner_read | fs::perms::owner_write); !w) return w;
  if (auto w = WriteFile(db + "/ca.cnf", CaConfig(db), fs::perms::owner_read | fs::perms::owner_write); !w) return w;
  if (auto r = OpenSsl({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", k.ca_key()}, k.ca_key()); !r) {
    return r;
  }
  fs::permissions(k.ca_key(), fs::perms::owner_read | fs::perms::owner_write, ec);
  const long days = std::max<long>(1, static_cast<long>((ca.to - ca.from) / 86400));
  if (auto r = OpenSsl({"req", "-x509", "-new", "-key", k.ca_key(), "-sha256", "-days", std::to_string(days), "-subj",
                        "/O=vfleet/CN=vfleet CA", "-out", k.ca_certificate(), "-addext",
                        "basicConstraints=critical,CA:TRUE", "-addext",
                        "keyUsage=critical,keyCertSign,cRLSign,digitalSignature"},
                       k.ca_certificate());
      !r) {
    return r;
  }
  if (auto w = WriteFile(k.governance_xml(), GovernanceXml(), fs::perms::owner_read | fs::perms::owner_write |
                                                                  fs::perms::group_read | fs::perms::others_read);
      !w) {
    return w;
  }
  return Sign(k, k.governance_xml(), k.governance());
}

Result<bool> IssueIdentity(const security::Keystore& k, const std::string& role, Validity validity) {
  auto grant = security::GrantOf(role);
  if (!grant) return grant.errors();
  std::error_code ec;
  if (!fs::is_regular_file(k.ca_key(), ec)) {
    return Error{k.ca_key(), (ec && ec != std::errc::no_such_file_or_directory ? "cannot be read (" + ec.message() + ")"
                                                                               : std::string("missing")) +
                                 ": issuing an identity needs the CA's key (vfleet-keys init makes it)"};
  }
  const security::IdentityFiles f = k.Identity(role);
  fs::remove_all(f.dir, ec);
  fs::create_directories(f.dir, ec);
  if (ec) return Error{f.dir, "cannot be created: " + ec.message()};
  const std::string csr = f.dir + "/request.csr";
  if (auto r = OpenSsl({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", f.private_key}, f.private_key);
      !r) {
    return r;
  }
  fs::permissions(f.private_key, fs::perms::owner_read | fs::perms::owner_write, ec);
  const std::string cn = OpaqueName();
  if (auto r = OpenSsl({"req", "-new", "-key", f.private_key, "-subj", "/O=vfleet/CN=" + cn, "-out", csr}, csr); !r) {
    return r;
  }
  const std::string db = k.dir() + "/private/db";
  if (auto r = OpenSsl({"ca", "-batch", "-config", db + "/ca.cnf", "-cert", k.ca_certificate(), "-keyfile", k.ca_key(),
                        "-in", csr, "-out", f.certificate, "-startdate", OpenSslDate(validity.from), "-enddate",
                        OpenSslDate(validity.to), "-notext"},
                       f.certificate);
      !r) {
    return r;
  }
  fs::remove(csr, ec);
  const std::string xml = PermissionsXml("CN=" + cn + ",O=vfleet", *grant, XmlDate(validity.from), XmlDate(validity.to));
  if (auto w = WriteFile(f.permissions_xml, xml, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                                                     fs::perms::others_read);
      !w) {
    return w;
  }
  if (auto r = Sign(k, f.permissions_xml, f.permissions); !r) return r;
  // A role issued again is no longer revoked.
  const auto revoked = k.Revoked();
  std::string kept;
  for (const auto& r : revoked) {
    if (r != role) kept += r + "\n";
  }
  if (revoked.size() != 0) return WriteFile(k.revoked_list(), kept, fs::perms::owner_read | fs::perms::owner_write);
  return true;
}

Result<bool> RevokeIdentity(const security::Keystore& k, const std::string& role) {
  const security::IdentityFiles f = k.Identity(role);
  std::error_code ec;
  if (!fs::is_directory(f.dir, ec)) return Error{f.dir, "no identity '" + role + "' in this keystore"};
  fs::remove_all(f.dir, ec);
  if (ec) return Error{f.dir, "cannot be removed: " + ec.message()};
  std::ofstream out(k.revoked_list(), std::ios::app);
  out << role << "\n";
  if (!out) return Error{k.revoked_list(), "cannot be written"};
  return true;
}

}  // namespace vfleet::keys
