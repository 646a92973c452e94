#pragma once
// The run's processes under supervision, as systemd or a ROS 2 launch with respawn keep theirs:
// each process has a restart policy (never, on failure, always), restarts after a backoff that
// doubles from backoff_s up to max_backoff_s, at most max_restarts times. A process that ends
// with exit status 0 has finished (services exit 0 once the run is over or on SIGTERM); one
// killed by a signal or exiting non-zero has failed. Exit status 2 (the services' "invalid
// input": a bad profile, scenario or argument) is never restarted, as the systemd units'
// RestartPreventExitStatus=2. Every death is a Fault, whether it is restarted or not; the run
// goes on while a process restarts.

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "services/launch/process_group.hpp"

namespace vfleet::launch {

inline constexpr int kRefusedInputExit = 2;

// One death of a supervised process.
struct Fault {
  std::string process;
  int exit_code = 0;            // >= 0: exited with it; < 0: killed by signal -exit_code
  double t_s = 0;               // simulated time when the death was noticed
  std::optional<double> restarted_at_t_s;  // simulated time of the restart, if there was one
  bool gave_up = false;         // not restarted: its policy, or the restarts ran out

  std::string Cause() const;    // "killed by signal 9 (Killed)" or "exit status 3"
};

class Supervisor {
 public:
  using SteadyTime = std::chrono::steady_clock::time_point;

  // Starts the process now; false (with the reason) if it cannot be started.
  bool Start(const ProcessSpec& spec, const scenario::RestartPolicy& policy, std::string& error);

  // Reaps the processes that ended and restarts those due; `sim_t_s` stamps what happens.
  // Returns what changed since the last call: new faults and new restarts (as indices into
  // faults()), and processes that ended cleanly.
  struct Changes {
    std::vector<std::size_t> died;       // faults() entries
    std::vector<std::size_t> restarted;  // faults() entries whose restart happened now
    std::vector<std::string> finished;   // exited 0
    std::vector<std::string> errors;     // restarts that could not be made
  };
  Changes Poll(double sim_t_s, SteadyTime now = std::chrono::steady_clock::now());

  // Stops supervising (no more restarts), SIGTERM to all, SIGKILL after `grace`; `last` only
  // once the others have ended.
  std::vector<ExitInfo> StopAll(std::chrono::milliseconds grace, const std::string& last = "");
  std::optional<ExitInfo> WaitFor(const std::string& name, std::chrono::milliseconds timeout);

  bool Running(const std::string& name) const { return group_.Running(name); }
  // Dead and waiting for its restart.
  bool Restarting(const std::string& name) const;
  // Dead for good: its policy said no, or its restarts ran out.
  bool GaveUp(const std::string& name) const;
  // The process's id while it runs (for fault-injection tests), else nullopt.
  std::optional<int> Pid(const std::string& name) const { return group_.Pid(name); }
  const std::vector<Fault>& faults() const noexcept { return faults_; }
  const std::vector<ExitInfo>& reaped() const noexcept { return group_.reaped(); }

 private:
  struct Entry {
    ProcessSpec spec;
    scenario::RestartPolicy policy;
    int restarts = 0;
    std::optional<SteadyTime> restart_at;  // pending restart
    std::optional<std::size_t> fault;       // the fault the pending restart answers
    bool gave_up = false;
  };

  ProcessGroup group_;
  std::map<std::string, Entry> entries_;
  std::vector<Fault> faults_;
  bool stopping_ = false;
};

}  // namespace vfleet::launch
