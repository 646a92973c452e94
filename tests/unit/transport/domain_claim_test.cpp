// Claimed DDS domain ids: one holder at a time, a search that skips held ones, and no claim that
// outlives its holder or leaks into a child it starts.
#include <catch2/catch.hpp>

#include <signal.h>
#include <stdlib.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "common/transport/domain_claim.hpp"

extern char** environ;

namespace vfleet::transport {
namespace {

using Outcome = DomainClaim::Outcome;

// The claims of this test process live in a folder of their own: nothing else on the host (the
// other test cases, run as processes of their own at the same time, a real fleet) meets them.
const std::string& LockDir() {
  struct TempDir {
    TempDir() {
      std::string pattern = (std::filesystem::temp_directory_path() / "vfleet-claim-test-XXXXXX").string();
      if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
      path = pattern;
    }
    ~TempDir() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
    std::string path;
  };
  static const TempDir dir;
  return dir.path;
}

DomainClaim Take(int domain_id) { return DomainClaim::Take(domain_id, LockDir()); }
std::optional<DomainClaim> FirstFree(int first, int last, int start) {
  return DomainClaim::FirstFree(first, last, start, LockDir());
}

constexpr int kFirst = 20;
constexpr int kLast = 26;

// What a claim of `domain_id` gives in a forked child, the way another process sees it.
Outcome OutcomeInAnotherProcess(int domain_id) {
  const pid_t child = ::fork();
  if (child == 0) _exit(static_cast<int>(Take(domain_id).outcome()));
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  return static_cast<Outcome>(WEXITSTATUS(status));
}

TEST_CASE("a domain id has one holder at a time, until the holder lets go", "[domain_claim]") {
  {
    const DomainClaim first = Take(kFirst);
    REQUIRE(first.outcome() == Outcome::kClaimed);
    CHECK(first.domain_id() == kFirst);
    CHECK(Take(kFirst).outcome() == Outcome::kHeld);
    CHECK(OutcomeInAnotherProcess(kFirst) == Outcome::kHeld);
    CHECK(OutcomeInAnotherProcess(kFirst + 2) == Outcome::kClaimed);
  }
  CHECK(OutcomeInAnotherProcess(kFirst) == Outcome::kClaimed);
  CHECK(Take(kFirst).outcome() == Outcome::kClaimed);
}

TEST_CASE("a moved claim keeps the hold, a replaced one lets go", "[domain_claim]") {
  DomainClaim claim = Take(kFirst);
  REQUIRE(claim.outcome() == Outcome::kClaimed);
  DomainClaim moved = std::move(claim);
  CHECK(OutcomeInAnotherProcess(kFirst) == Outcome::kHeld);
  moved = Take(kFirst + 2);
  CHECK(moved.outcome() == Outcome::kClaimed);
  CHECK(OutcomeInAnotherProcess(kFirst) == Outcome::kClaimed);
  CHECK(OutcomeInAnotherProcess(kFirst + 2) == Outcome::kHeld);
}

TEST_CASE("the search skips held ids and wraps around", "[domain_claim]") {
  const DomainClaim held = Take(kFirst + 2);
  REQUIRE(held.outcome() == Outcome::kClaimed);
  const auto from_start = FirstFree(kFirst, kFirst + 3, kFirst + 2);
  REQUIRE(from_start.has_value());
  CHECK(from_start->domain_id() == kFirst + 3);  // the start is held: the next one
  const auto wrapped = FirstFree(kFirst, kFirst + 3, kFirst + 3);
  REQUIRE(wrapped.has_value());
  CHECK(wrapped->domain_id() == kFirst);  // past the last: round to the first
  const auto outside = FirstFree(kFirst, kFirst + 3, kLast + 10);
  REQUIRE(outside.has_value());
  CHECK(outside->domain_id() == kFirst + 1);  // a start outside the range: from its first on
  CHECK_FALSE(FirstFree(kFirst, kFirst + 3, kFirst).has_value());  // all four held
  CHECK_FALSE(FirstFree(kFirst + 1, kFirst, kFirst).has_value());  // an empty range
}

TEST_CASE("a child started by the holder does not keep the claim", "[domain_claim]") {
  std::optional<DomainClaim> claim = Take(kFirst);
  REQUIRE(claim->outcome() == Outcome::kClaimed);
  pid_t child = -1;
  char sleep_program[] = "/bin/sleep";
  char seconds[] = "60";
  char* argv[] = {sleep_program, seconds, nullptr};
  REQUIRE(::posix_spawn(&child, sleep_program, nullptr, nullptr, argv, environ) == 0);
  claim.reset();
  CHECK(OutcomeInAnotherProcess(kFirst) == Outcome::kClaimed);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
}

}  // namespace
}  // namespace vfleet::transport
