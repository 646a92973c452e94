#include "tests/support/peer_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "common/transport/domain_claim.hpp"

extern char** environ;

namespace vfleet::transport::test {
namespace {

void CloseFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

PeerProcess::PeerProcess(const std::string& program, const std::vector<std::string>& args) {
  // A peer that died must fail the test through its exit status, not kill it with SIGPIPE.
  ::signal(SIGPIPE, SIG_IGN);
  int to_child[2];
  int from_child[2];
  if (::pipe2(to_child, O_CLOEXEC) != 0 || ::pipe2(from_child, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, to_child[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, from_child[1], STDOUT_FILENO);

  std::vector<std::string> storage;
  storage.push_back(program);
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);

  const int rc = ::posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(to_child[0]);
  ::close(from_child[1]);
  stdin_fd_ = to_child[1];
  stdout_fd_ = from_child[0];
  if (rc != 0) {
    CloseFd(stdin_fd_);
    CloseFd(stdout_fd_);
    pid_ = -1;
    throw std::runtime_error("posix_spawn " + program + ": " + std::strerror(rc));
  }
}

PeerProcess::~PeerProcess() {
  Release();
  if (pid_ > 0) Finish(std::chrono::milliseconds(5000));
  CloseFd(stdout_fd_);
}

void PeerProcess::Release() { CloseFd(stdin_fd_); }

void PeerProcess::Send(const std::string& line) {
  const std::string data = line + "\n";
  if (stdin_fd_ < 0 || ::write(stdin_fd_, data.data(), data.size()) != static_cast<ssize_t>(data.size())) {
    throw std::runtime_error("cannot write to the peer's stdin");
  }
}

bool PeerProcess::ReadSome(std::chrono::steady_clock::time_point deadline) {
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (stdout_fd_ < 0 || left.count() <= 0) return stdout_fd_ >= 0;
    pollfd pfd{stdout_fd_, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return true;
    char buffer[4096];
    const ssize_t n = ::read(stdout_fd_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      CloseFd(stdout_fd_);
      return false;
    }
    output_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }
}

bool PeerProcess::WaitForLine(const std::string& line, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (("\n" + output_).find("\n" + line + "\n") != std::string::npos) return true;
    if (std::chrono::steady_clock::now() >= deadline || !ReadSome(deadline)) return false;
  }
}

int PeerProcess::Finish(std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return -1;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (stdout_fd_ >= 0 && std::chrono::steady_clock::now() < deadline) ReadSome(deadline);
  const bool closed = stdout_fd_ < 0;
  if (!closed) ::kill(pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  CloseFd(stdout_fd_);
  if (!closed || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

int TestDomainId() {
  static const std::optional<DomainClaim> claim = []() -> std::optional<DomainClaim> {
    if (const char* forced = std::getenv("VFLEET_TEST_DOMAIN")) return DomainClaim::Take(std::atoi(forced));
    return DomainClaim::FirstFree(100, 139, 100 + static_cast<int>(::getpid() % 40));
  }();
  if (!claim) throw std::runtime_error("every test DDS domain of 100..139 is held by another process of this host");
  return claim->domain_id();
}

}  // namespace vfleet::transport::test
