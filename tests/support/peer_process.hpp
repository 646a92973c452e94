#pragma once
// A child process (transport_peer) with a pipe to its stdin and from its stdout. The peer runs
// until its stdin is closed (or it is done) so the test decides when it may leave; waiting for it
// is event-driven (poll on its stdout) with a deadline, never a fixed sleep.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace vfleet::transport::test {

class PeerProcess {
 public:
  // Starts `program` with `args` (argv[1..]); throws std::runtime_error if it cannot.
  PeerProcess(const std::string& program, const std::vector<std::string>& args);
  ~PeerProcess();  // closes stdin and, if still needed, kills the child: never leaves one behind
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  // Writes `line` and a newline to the child's stdin.
  void Send(const std::string& line);
  // Reads the child's stdout until a line equal to `line` arrives (true), or the child closed it
  // or `timeout` passed (false).
  bool WaitForLine(const std::string& line, std::chrono::milliseconds timeout);

  // Closes the child's stdin: it finishes and exits.
  void Release();

  // Waits until the child closed its stdout (exited) or `timeout` passed, then reaps it. Returns
  // its exit status (-1 if it had to be killed or died of a signal); its output is in output().
  int Finish(std::chrono::milliseconds timeout);

  const std::string& output() const { return output_; }

 private:
  // Appends what the child wrote until `timeout`; false once its stdout is closed.
  bool ReadSome(std::chrono::steady_clock::time_point deadline);

  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int stdout_fd_ = -1;
  std::string output_;
};

// A domain id of this test process: VFLEET_TEST_DOMAIN if set, else one of 100..139 that no
// other running process of this host has claimed (transport::DomainClaim), held until this
// process ends, so parallel test processes (ctest -j, other checkouts) never meet. The
// integration tests' fixed ids (140 and above) run serially.
int TestDomainId();

}  // namespace vfleet::transport::test
