#pragma once
// The processes of a run: each started with its own log file, watched, and stopped cleanly
// (SIGTERM, then SIGKILL after a grace period) at the end or on Ctrl-C.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace vfleet::launch {

struct ProcessSpec {
  std::string name;               // e.g. "boat-sail1"
  std::vector<std::string> argv;  // argv[0] is the executable's path
  std::string log_path;
  bool append_log = false;  // add to the log (a restart) instead of starting it afresh
};

struct ExitInfo {
  std::string name;
  int code = 0;     // exit status, or -signal
  double cpu_s = 0;         // user + system time the process used
  long max_rss_kb = 0;      // its peak resident memory (VmHWM, sampled at every Poll)
  std::string Describe() const;
};

class ProcessGroup {
 public:
  ~ProcessGroup();
  // Starts the process; false (with the reason in error) if it could not be started.
  bool Start(const ProcessSpec& spec, std::string& error);
  // Reaps processes that ended since the last call.
  std::vector<ExitInfo> Poll();
  bool Running(const std::string& name) const;
  std::size_t running() const;
  // SIGTERM to all, wait up to grace, then SIGKILL; returns how each ended. The process named
  // `last` is stopped only once the others have ended.
  std::vector<ExitInfo> StopAll(std::chrono::milliseconds grace, const std::string& last = "");
  // Waits for one named process to end by itself, up to timeout.
  std::optional<ExitInfo> WaitFor(const std::string& name, std::chrono::milliseconds timeout);
  // The pid of the running process of that name.
  std::optional<int> Pid(const std::string& name) const;

 private:
  struct Child {
    std::string name;
    pid_t pid;
    bool alive;
    long peak_rss_kb = 0;  // VmHWM, sampled while it runs
  };
  // VmHWM is a high-water mark: sampled at most every 200 ms (Poll() runs once per loop of the
  // launcher), it still catches the peak of all but the last 200 ms of a process.
  void SampleMemory();
  std::chrono::steady_clock::time_point sampled_{};
  std::vector<Child> children_;
  std::vector<ExitInfo> reaped_;  // every child that ended, with its resource use

 public:
  const std::vector<ExitInfo>& reaped() const noexcept { return reaped_; }
};

}  // namespace vfleet::launch
