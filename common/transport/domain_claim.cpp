#include "common/transport/domain_claim.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>
#include <utility>

namespace vfleet::transport {
namespace {

int OpenLockFile(int domain_id, const std::string& lock_dir) {
  const std::string path = lock_dir + "/vfleet-domain-" + std::to_string(domain_id) + ".lock";
  // Read-only is enough for flock, and lets a file another user made serve this one too. Close-on-
  // exec: the launcher's children must not keep its claim alive after it ends.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0644);
  return fd;
}

}  // namespace

DomainClaim DomainClaim::Take(int domain_id, const std::string& lock_dir) {
  const int fd = OpenLockFile(domain_id, lock_dir);
  if (fd < 0) return DomainClaim(domain_id, Outcome::kUnchecked, -1);
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return DomainClaim(domain_id, Outcome::kClaimed, fd);
  ::close(fd);
  return DomainClaim(domain_id, Outcome::kHeld, -1);
}

std::optional<DomainClaim> DomainClaim::FirstFree(int first, int last, int start, const std::string& lock_dir) {
  if (last < first) return std::nullopt;
  const int count = last - first + 1;
  const int offset = start >= first && start <= last ? start - first : 0;
  for (int i = 0; i < count; ++i) {
    DomainClaim claim = Take(first + (offset + i) % count, lock_dir);
    if (claim.outcome() != Outcome::kHeld) return claim;
  }
  return std::nullopt;
}

DomainClaim::DomainClaim(DomainClaim&& other) noexcept
    : domain_id_(other.domain_id_), outcome_(other.outcome_), fd_(std::exchange(other.fd_, -1)) {}

DomainClaim& DomainClaim::operator=(DomainClaim&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    domain_id_ = other.domain_id_;
    outcome_ = other.outcome_;
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

DomainClaim::~DomainClaim() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace vfleet::transport
