// vfleet-keys: makes, extends and checks the keystore of a secure fleet (DDS Security).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>

#include "common/msgs/names.hpp"
#include "common/scenario/scenario.hpp"
#include "common/security/keystore.hpp"
#include "common/security/roles.hpp"
#include "services/common/command_line.hpp"
#include "services/keys/keystore_maker.hpp"

namespace {

using vfleet::security::Keystore;

constexpr double kDay = 86400.0;

// "a,b,c" -> {a, b, c}; every entry a boat id, none twice (else why, in `error`).
std::vector<std::string> SplitIds(const std::string& text, std::string& error) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text + ",") {
    if (c != ',') {
      cur += c;
      continue;
    }
    if (!vfleet::msgs::ValidBoatId(cur)) {
      error = "'" + cur + "' is not a boat id (" + std::string(vfleet::msgs::kBoatIdRule) + ")";
      return {};
    }
    if (std::find(out.begin(), out.end(), cur) != out.end()) {
      error = "'" + cur + "' is given twice";
      return {};
    }
    out.push_back(cur);
    cur.clear();
  }
  return out;
}

// A time given as YYYY-MM-DD (UTC midnight), or now. Only a day of the calendar: 2026-02-30
// is refused, not taken for March 2.
bool ParseDate(const std::string& text, std::time_t& out) {
  if (text.empty()) {
    out = std::time(nullptr);
    return true;
  }
  int y = 0, m = 0, d = 0;
  char tail = 0;
  const bool shape = text.size() == 10 && text[4] == '-' && text[7] == '-' &&
                     std::all_of(text.begin(), text.end(), [](char c) { return c == '-' || (c >= '0' && c <= '9'); });
  if (!shape || std::sscanf(text.c_str(), "%4d-%2d-%2d%c", &y, &m, &d, &tail) != 3 || y < 1970) return false;
  std::tm tm{};
  tm.tm_year = y - 1900;
  tm.tm_mon = m - 1;
  tm.tm_mday = d;
  out = timegm(&tm);
  std::tm back{};
  gmtime_r(&out, &back);
  return back.tm_year == tm.tm_year && back.tm_mon == m - 1 && back.tm_mday == d;
}

// The latest end of validity an X.509 certificate can state (GeneralizedTime's 9999-12-31).
constexpr std::time_t kLastCertificateTime = 253402300799;

// The boat ids of a scenario file; none, its errors said, if it does not load.
std::optional<std::vector<std::string>> ScenarioBoatIds(const std::string& path) {
  auto s = vfleet::scenario::LoadScenario(path);
  if (!s) {
    std::cerr << vfleet::ToString(s.errors()) << '\n';
    return std::nullopt;
  }
  return s->BoatIds();
}

void PrintReport(const vfleet::security::IdentityReport& r) {
  std::printf("  %-14s valid %s to %s (%.0f days left)\n", r.role.c_str(), r.not_before.c_str(), r.not_after.c_str(),
              r.days_left);
}

int Issue(const Keystore& k, const std::vector<std::string>& roles, vfleet::keys::Validity v) {
  for (const auto& role : roles) {
    if (auto r = vfleet::keys::IssueIdentity(k, role, v); !r) {
      std::cerr << "vfleet-keys: " << vfleet::ToString(r.errors()) << '\n';
      return 1;
    }
    auto report = vfleet::security::CheckIdentity(k, role, std::max(v.from, std::time(nullptr)));
    if (report) PrintReport(*report);
    else std::printf("  %-14s issued: %s\n", role.c_str(), vfleet::ToString(report.errors()).c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vfleet-keys: the keystore of a secure fleet (DDS Security: PKI-DH authentication, signed "
               "governance and permissions, AES-GCM encryption). One CA, one identity per process role "
               "(shore, physics, ais, launch, boat-ID), each role allowed only its own topics. Made with "
               "Debian's openssl. Exit 0 done, 1 a problem (said in words), 2 bad arguments."};
  app.require_subcommand(1);
  std::string dir, scenario_path, ids_text, valid_from, id;
  double days = 365;
  bool force = false;

  auto* init = app.add_subcommand("init", "Create a keystore: the CA, the governance, and every role's identity");
  init->add_option("DIR", dir, "Keystore folder (created)")->required();
  init->add_option("--scenario", scenario_path, "The fleet's scenario: one boat identity per boat");
  init->add_option("--ids", ids_text, "Boat ids, comma-separated (a fleet without a scenario)");
  init->add_option("--days", days, "Validity of the identities in days (default 365; the CA: 10 years)")
      ->check(vfleet::service::FiniteIn(1.0, 36500.0));
  init->add_option("--valid-from", valid_from, "YYYY-MM-DD: identities valid from that day (default now)");
  init->add_flag("--force", force, "Replace a keystore already in DIR (a new CA: every old identity stops working)");

  auto* add = app.add_subcommand("add-boat", "Issue one more boat's identity from the keystore's CA");
  add->add_option("DIR", dir, "Keystore folder")->required();
  add->add_option("ID", id, "Boat id")->required();
  add->add_option("--days", days, "Validity in days (default 365)")->check(vfleet::service::FiniteIn(-36500.0, 36500.0));
  add->add_option("--valid-from", valid_from, "YYYY-MM-DD: valid from that day (default now)");

  auto* revoke = app.add_subcommand("revoke", "Retire a boat (or another role): its identity is removed and listed "
                                              "as revoked; see the README for what that can and cannot stop");
  revoke->add_option("DIR", dir, "Keystore folder")->required();
  revoke->add_option("ID", id, "Boat id, or a role (boat-ID, shore, ...)")->required();

  auto* check = app.add_subcommand("check", "Explain what is wrong with a keystore, or print every identity's dates");
  check->add_option("DIR", dir, "Keystore folder")->required();
  check->add_option("--scenario", scenario_path,
                    "The fleet's scenario: every one of its boats must have an identity too");

  if (const auto exit_status = vfleet::service::ParseCommandLine(app, argc, argv)) return *exit_status;
  const Keystore k(dir);
  std::time_t from = 0;
  if (!ParseDate(valid_from, from)) {
    std::cerr << "vfleet-keys: --valid-from expects a day of the calendar as YYYY-MM-DD (1970 or later), got '"
              << valid_from << "'\n";
    return 2;
  }
  const vfleet::keys::Validity validity{from, from + static_cast<std::time_t>(days * kDay)};
  if (validity.to > kLastCertificateTime) {
    std::cerr << "vfleet-keys: --valid-from " << valid_from << " and --days " << days
              << " end after 9999-12-31, the last day a certificate can name\n";
    return 2;
  }

  if (*init) {
    std::vector<std::string> ids;
    if (!scenario_path.empty() == !ids_text.empty()) {
      std::cerr << "vfleet-keys init: give the fleet's boats with --scenario FILE or --ids A,B,... (one of them)\n";
      return 2;
    }
    if (!scenario_path.empty()) {
      auto boats = ScenarioBoatIds(scenario_path);
      if (!boats) return 2;
      ids = *boats;
    } else {
      std::string error;
      ids = SplitIds(ids_text, error);
      if (!error.empty()) {
        std::cerr << "vfleet-keys init: --ids " << ids_text << ": " << error << "\n";
        return 2;
      }
    }
    if (force) {
      std::error_code ec;
      std::filesystem::remove_all(k.dir(), ec);
    }
    const std::time_t now = std::time(nullptr);
    if (auto r = vfleet::keys::CreateAuthority(k, {now, now + static_cast<std::time_t>(3650 * kDay)}); !r) {
      std::cerr << "vfleet-keys: " << vfleet::ToString(r.errors()) << '\n';
      return 1;
    }
    std::printf("vfleet-keys: keystore %s: CA %s, governance %s\n", k.dir().c_str(), k.ca_certificate().c_str(),
                k.governance().c_str());
    const int rc = Issue(k, vfleet::security::FleetRoles(ids), validity);
    if (rc == 0) {
      std::printf("The CA's key is %s: keep it where the keystore is managed, not on the boats.\n",
                  k.ca_key().c_str());
    }
    return rc;
  }
  if (*add) {
    if (!vfleet::msgs::ValidBoatId(id)) {
      std::cerr << "vfleet-keys add-boat: '" << id << "' is not a boat id (" << vfleet::msgs::kBoatIdRule << ")\n";
      return 2;
    }
    return Issue(k, {"boat-" + id}, validity);
  }
  if (*revoke) {
    const std::string role = vfleet::security::GrantOf(id) ? id : "boat-" + id;
    if (auto r = vfleet::keys::RevokeIdentity(k, role); !r) {
      std::cerr << "vfleet-keys: " << vfleet::ToString(r.errors()) << '\n';
      return 1;
    }
    std::printf("vfleet-keys: '%s' revoked: its identity is deleted from %s and listed in %s, so vfleet refuses it\n"
                "from this keystore. A copy of its files made before stays valid to the DDS plugins until its\n"
                "certificate expires (these versions check no revocation list): to shut a stolen identity out,\n"
                "make a new keystore (init --force) and give every process its new files.\n",
                role.c_str(), k.dir().c_str(), k.revoked_list().c_str());
    return 0;
  }
  // check
  const auto fleet_ids = scenario_path.empty() ? std::vector<std::string>() : ScenarioBoatIds(scenario_path);
  if (!fleet_ids) return 2;
  const std::time_t now = std::time(nullptr);
  int problems = 0;
  std::error_code ec;
  if (!std::filesystem::is_directory(k.dir(), ec)) {
    std::printf("no keystore at %s (vfleet-keys init makes one)\n", k.dir().c_str());
    return 1;
  }
  const vfleet::Errors governance = vfleet::security::CheckGovernance(k, now);
  if (!governance.empty()) {
    std::printf("CA and governance: PROBLEM\n%s\n", vfleet::ToString(governance).c_str());
    return 1;
  }
  std::printf("CA and governance: OK (%s)\n", k.dir().c_str());
  // Every role the keystore holds, and every role a fleet needs whether it is there or not:
  // the services' and the observer's always, the boats' of --scenario.
  std::vector<std::string> roles = vfleet::security::FleetRoles(*fleet_ids);
  for (const auto& role : k.Roles()) {
    if (std::find(roles.begin(), roles.end(), role) == roles.end()) roles.push_back(role);
  }
  for (const auto& role : roles) {
    auto report = vfleet::security::CheckIdentity(k, role, now);
    if (report) {
      PrintReport(*report);
      if (report->days_left < 30) std::printf("    expires within 30 days: renew it with add-boat (or init)\n");
    } else {
      ++problems;
      std::printf("  %-14s PROBLEM\n", role.c_str());
      for (const auto& e : report.errors()) std::printf("    %s: %s\n", e.where.c_str(), e.message.c_str());
    }
  }
  for (const auto& r : k.Revoked()) std::printf("  %-14s revoked\n", r.c_str());
  return problems == 0 ? 0 : 1;
}
