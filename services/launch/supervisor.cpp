#include "services/launch/supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vfleet::launch {

std::string Fault::Cause() const {
  if (exit_code == kRefusedInputExit) return "exit status 2 (it refused its input or configuration)";
  if (exit_code >= 0) return "exit status " + std::to_string(exit_code);
  return "killed by signal " + std::to_string(-exit_code) + " (" + strsignal(-exit_code) + ")";
}

bool Supervisor::Start(const ProcessSpec& spec, const scenario::RestartPolicy& policy, std::string& error) {
  if (!group_.Start(spec, error)) return false;
  entries_[spec.name] = Entry{spec, policy, 0, std::nullopt, std::nullopt, false};
  return true;
}

bool Supervisor::Restarting(const std::string& name) const {
  auto it = entries_.find(name);
  return it != entries_.end() && it->second.restart_at.has_value();
}

bool Supervisor::GaveUp(const std::string& name) const {
  auto it = entries_.find(name);
  return it != entries_.end() && it->second.gave_up;
}

Supervisor::Changes Supervisor::Poll(double sim_t_s, SteadyTime now) {
  Changes changes;
  for (const ExitInfo& ended : group_.Poll()) {
    auto it = entries_.find(ended.name);
    if (it == entries_.end()) continue;
    Entry& e = it->second;
    const bool failed = ended.code != 0;
    if (!failed && e.policy.restart != scenario::Restart::kAlways) {
      changes.finished.push_back(ended.name);
      continue;
    }
    Fault f;
    f.process = ended.name;
    f.exit_code = ended.code;
    f.t_s = sim_t_s;
    // A process that refused its input would refuse it again: restarting it cannot help.
    const bool wanted = !stopping_ && e.policy.restart != scenario::Restart::kNever && ended.code != kRefusedInputExit;
    if (wanted && e.restarts < e.policy.max_restarts) {
      // The n-th restart waits backoff * 2^(n-1), capped.
      const double wait = std::min(e.policy.max_backoff_s, e.policy.backoff_s * std::pow(2.0, e.restarts));
      e.restart_at = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(wait));
      e.fault = faults_.size();
    } else {
      f.gave_up = true;
      e.gave_up = true;
    }
    faults_.push_back(f);
    changes.died.push_back(faults_.size() - 1);
  }
  for (auto& [name, e] : entries_) {
    if (!e.restart_at || stopping_ || now < *e.restart_at) continue;
    e.restart_at.reset();
    ++e.restarts;
    ProcessSpec again = e.spec;
    again.append_log = true;  // the log keeps what the process said before it died
    std::string error;
    if (group_.Start(again, error)) {
      faults_[*e.fault].restarted_at_t_s = sim_t_s;
      changes.restarted.push_back(*e.fault);
    } else {
      faults_[*e.fault].gave_up = true;
      e.gave_up = true;
      changes.errors.push_back(error);
    }
    e.fault.reset();
  }
  return changes;
}

std::vector<ExitInfo> Supervisor::StopAll(std::chrono::milliseconds grace, const std::string& last) {
  stopping_ = true;
  for (auto& [name, e] : entries_) e.restart_at.reset();
  return group_.StopAll(grace, last);
}

std::optional<ExitInfo> Supervisor::WaitFor(const std::string& name, std::chrono::milliseconds timeout) {
  return group_.WaitFor(name, timeout);
}

}  // namespace vfleet::launch
