#pragma once
// A DDS domain id held by one process of this host for as long as it lives, so that two fleets
// (or test processes) started side by side never share a domain.
//
// The hold is an flock on /tmp/vfleet-domain-<id>.lock: the kernel drops it when the holder ends,
// however it ends, so no stale claim outlives a crash. Only vfleet processes that claim (the
// launcher, the transport tests) see each other; a process that joins a fleet (a boat, the shore
// tool) uses the fleet's domain without claiming it. Neighbouring domains need no claim: the
// profiles keep each domain's discovery inside its own ports (deploy/dds/README.md).

#include <optional>
#include <string>

namespace vfleet::transport {

// Where the lock files are: one folder for every vfleet process of the host.
inline constexpr const char* kDomainLockDir = "/tmp";

class DomainClaim {
 public:
  enum class Outcome {
    kClaimed,    // this process holds the id now
    kHeld,       // another live process holds it
    kUnchecked,  // the lock file cannot be made here (no writable /tmp): the id is not held
  };

  // Tries to hold `domain_id` (never waits). `lock_dir`: another folder only for tests that must
  // not meet the host's real claims.
  static DomainClaim Take(int domain_id, const std::string& lock_dir = kDomainLockDir);
  // The first id of [first, last] that this process could hold, searched from `start` (from
  // `first` if `start` is outside the range) and wrapping around; nullopt when others hold every
  // one. Where no lock file can be made: `start`, unchecked.
  static std::optional<DomainClaim> FirstFree(int first, int last, int start,
                                              const std::string& lock_dir = kDomainLockDir);

  DomainClaim(DomainClaim&& other) noexcept;
  DomainClaim& operator=(DomainClaim&& other) noexcept;
  DomainClaim(const DomainClaim&) = delete;
  DomainClaim& operator=(const DomainClaim&) = delete;
  ~DomainClaim();

  int domain_id() const { return domain_id_; }
  Outcome outcome() const { return outcome_; }

 private:
  DomainClaim(int domain_id, Outcome outcome, int fd) : domain_id_(domain_id), outcome_(outcome), fd_(fd) {}

  int domain_id_;
  Outcome outcome_;
  int fd_;  // the held lock file, or -1
};

}  // namespace vfleet::transport
