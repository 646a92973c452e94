// Keystores made as vfleet-keys makes them (services/keys/), and what CheckIdentity says of
// good ones and of each way one can be wrong: dates, another CA, a foreign key, a missing grant,
// a revoked role, a tampered document.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/security/keystore.hpp"
#include "services/keys/keystore_maker.hpp"

namespace vfleet::security {
namespace {

namespace fs = std::filesystem;
constexpr std::time_t kDay = 86400;

struct Scratch {
  std::string dir = (fs::temp_directory_path() / ("vfleet-keystore-test-" + std::to_string(::getpid()))).string();
  Scratch() { fs::remove_all(dir); }
  ~Scratch() { fs::remove_all(dir); }
};

Keystore Make(const std::string& dir, std::time_t from, std::time_t to) {
  Keystore k(dir);
  const std::time_t now = std::time(nullptr);
  REQUIRE(keys::CreateAuthority(k, {now, now + 3650 * kDay}).ok());
  for (const char* role : {"shore", "boat-m1"}) REQUIRE(keys::IssueIdentity(k, role, {from, to}).ok());
  return k;
}

std::string Joined(const Errors& errors) { return ToString(errors); }

// A moment to check a keystore made at `now` at: the CA's notBefore is the time at which
// `openssl req -x509` ran, which on a loaded machine is the second after `now` (a check at `now`
// itself then finds the CA not yet valid).
std::time_t Soon(std::time_t now) { return now + 120; }

TEST_CASE("a fresh keystore passes its checks, with the subject and dates of each identity", "[security]") {
  Scratch s;
  const std::time_t now = std::time(nullptr);
  const Keystore k = Make(s.dir + "/a", now, now + 30 * kDay);
  CHECK(CheckGovernance(k, Soon(now)).empty());
  auto report = CheckIdentity(k, "boat-m1", Soon(now));
  REQUIRE(report.ok());
  // An opaque name: the handshake sends certificates in the clear.
  CHECK_THAT(report->subject, Catch::Matches("CN=vf-[0-9a-f]{16},O=vfleet"));
  CHECK(report->subject.find("m1") == std::string::npos);
  CHECK(report->days_left == Approx(30).margin(0.01));
  CHECK(k.Roles() == std::vector<std::string>{"boat-m1", "shore"});
}

TEST_CASE("expired and not yet valid certificates are refused, naming the file and the date", "[security]") {
  Scratch s;
  const std::time_t now = std::time(nullptr);
  const Keystore old = Make(s.dir + "/old", now - 60 * kDay, now - 30 * kDay);
  auto expired = CheckIdentity(old, "shore", Soon(now));
  REQUIRE_FALSE(expired.ok());
  CHECK_THAT(Joined(expired.errors()), Catch::Contains(old.Identity("shore").certificate + ": expired on "));
  CHECK_THAT(Joined(expired.errors()), Catch::Contains("its grant expired on"));

  const Keystore early = Make(s.dir + "/early", now + 30 * kDay, now + 60 * kDay);
  auto not_yet = CheckIdentity(early, "shore", Soon(now));
  REQUIRE_FALSE(not_yet.ok());
  CHECK_THAT(Joined(not_yet.errors()), Catch::Contains(early.Identity("shore").certificate + ": not valid before "));
}

TEST_CASE("an identity of another keystore, or another identity's key, is told apart", "[security]") {
  Scratch s;
  const std::time_t now = std::time(nullptr);
  const Keystore a = Make(s.dir + "/a", now, now + kDay * 30);
  const Keystore b = Make(s.dir + "/b", now, now + kDay * 30);
  fs::copy_file(b.Identity("shore").certificate, a.Identity("shore").certificate, fs::copy_options::overwrite_existing);
  auto foreign = CheckIdentity(a, "shore", Soon(now));
  REQUIRE_FALSE(foreign.ok());
  CHECK_THAT(Joined(foreign.errors()), Catch::Contains("not signed by this keystore's CA"));

  fs::copy_file(a.Identity("shore").private_key, a.Identity("boat-m1").private_key, fs::copy_options::overwrite_existing);
  auto wrong_key = CheckIdentity(a, "boat-m1", Soon(now));
  REQUIRE_FALSE(wrong_key.ok());
  CHECK_THAT(Joined(wrong_key.errors()), Catch::Contains("is not the key of"));

  // Another keystore's permissions: signed, but not by this CA.
  fs::copy_file(b.Identity("shore").permissions, a.Identity("shore").permissions, fs::copy_options::overwrite_existing);
  fs::copy_file(b.Identity("shore").certificate, a.Identity("shore").certificate, fs::copy_options::overwrite_existing);
  auto permissions = CheckIdentity(a, "shore", Soon(now));
  REQUIRE_FALSE(permissions.ok());
  CHECK_THAT(Joined(permissions.errors()), Catch::Contains("does not verify against this keystore's CA"));
}

TEST_CASE("a permissions document granting another subject, or edited after signing, is refused", "[security]") {
  Scratch s;
  const std::time_t now = std::time(nullptr);
  const Keystore k = Make(s.dir + "/k", now, now + kDay * 30);
  fs::copy_file(k.Identity("shore").permissions, k.Identity("boat-m1").permissions, fs::copy_options::overwrite_existing);
  auto other = CheckIdentity(k, "boat-m1", Soon(now));
  REQUIRE_FALSE(other.ok());
  CHECK_THAT(Joined(other.errors()), Catch::Contains("grants 'CN=vf-"));

  const std::string p7s = k.Identity("shore").permissions;
  std::string text;
  {
    std::ifstream in(p7s);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = text.find("vf_mission");
  REQUIRE(at != std::string::npos);
  text.replace(at, 10, "vf_missiox");
  std::ofstream(p7s, std::ios::trunc) << text;
  auto tampered = CheckIdentity(k, "shore", Soon(now));
  REQUIRE_FALSE(tampered.ok());
  CHECK_THAT(Joined(tampered.errors()), Catch::Contains("does not verify"));
}

TEST_CASE("a revoked role is refused, and an identity missing altogether says how to make one", "[security]") {
  Scratch s;
  const std::time_t now = std::time(nullptr);
  const Keystore k = Make(s.dir + "/k", now, now + kDay * 30);
  REQUIRE(keys::RevokeIdentity(k, "boat-m1").ok());
  auto revoked = CheckIdentity(k, "boat-m1", Soon(now));
  REQUIRE_FALSE(revoked.ok());
  CHECK_THAT(Joined(revoked.errors()), Catch::Contains("'boat-m1' was revoked"));
  CHECK_THAT(Joined(CheckIdentity(k, "boat-m9", Soon(now)).errors()), Catch::Contains("add-boat makes one"));
  CHECK(k.Revoked() == std::vector<std::string>{"boat-m1"});
  // Issued again, the role is no longer revoked.
  REQUIRE(keys::IssueIdentity(k, "boat-m1", {now, now + kDay}).ok());
  CHECK(CheckIdentity(k, "boat-m1", Soon(now)).ok());
  CHECK(k.Revoked().empty());
  // No keystore at all: said as such, not as a missing identity.
  const auto nowhere = CheckIdentity(Keystore(s.dir + "/none"), "shore", Soon(now));
  REQUIRE_FALSE(nowhere.ok());
  CHECK_THAT(Joined(nowhere.errors()), Catch::Contains("no keystore here (vfleet-keys init makes one)"));
}

TEST_CASE("a keystore whose files are loops of symbolic links or folders is an error naming the file, not a crash",
          "[security]") {
  Scratch s;
  const std::time_t now = std::time(nullptr);
  const Keystore k = Make(s.dir + "/k", now, now + kDay * 30);
  const IdentityFiles shore = k.Identity("shore");
  fs::remove(shore.private_key);
  fs::create_symlink(shore.private_key, shore.private_key);  // key.pem -> key.pem
  auto looped = CheckIdentity(k, "shore", Soon(now));
  REQUIRE_FALSE(looped.ok());
  CHECK_THAT(Joined(looped.errors()), Catch::Contains(shore.private_key + ": cannot be examined: "));
  fs::remove(k.governance());
  fs::create_directory(k.governance());
  CHECK_THAT(Joined(CheckGovernance(k, Soon(now))), Catch::Contains(k.governance() + ": is not a file"));
  // A role whose folder is a loop: no identity, as if missing; the keystore's roles leave it out.
  const IdentityFiles m1 = k.Identity("boat-m1");
  fs::remove_all(m1.dir);
  fs::create_directory_symlink(m1.dir, m1.dir);
  CHECK_THAT(Joined(CheckIdentity(k, "boat-m1", Soon(now)).errors()), Catch::Contains("no identity for 'boat-m1'"));
  CHECK(k.Roles() == std::vector<std::string>{"shore"});
  // vfleet-keys init refuses to overwrite even a looping CA certificate.
  const Keystore other(s.dir + "/other");
  fs::create_directories(other.dir());
  fs::create_symlink(other.ca_certificate(), other.ca_certificate());
  CHECK_THAT(Joined(keys::CreateAuthority(other, {now, now + kDay}).errors()), Catch::Contains("exists"));
}

}  // namespace
}  // namespace vfleet::security
