#include "services/launch/process_group.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <thread>

#include "services/common/service_support.hpp"

extern char** environ;

namespace vfleet::launch {
namespace {

int Decode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? -WTERMSIG(status) : -1; }

// Reaps pid if it has ended (or waits for it when block), filling in its exit and resource use.
bool Reap(pid_t pid, bool block, const std::string& name, ExitInfo& info) {
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, block ? 0 : WNOHANG, &usage) != pid) return false;
  info.name = name;
  info.code = Decode(status);
  info.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
               static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  info.max_rss_kb = usage.ru_maxrss;
  return true;
}

}  // namespace

std::string ExitInfo::Describe() const {
  if (code >= 0) return name + " exited with status " + std::to_string(code);
  return name + " was killed by signal " + std::to_string(-code) + " (" + strsignal(-code) + ")";
}

ProcessGroup::~ProcessGroup() { StopAll(std::chrono::milliseconds(3000)); }

bool ProcessGroup::Start(const ProcessSpec& spec, std::string& error) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, spec.log_path.c_str(),
                                   O_WRONLY | O_CREAT | (spec.append_log ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // Nothing else of the launcher's: Cyclone DDS opens its sockets without close-on-exec, and a
  // child holding the recorder's ports would keep them bound after the launcher is gone.
  posix_spawn_file_actions_addclosefrom_np(&actions, STDERR_FILENO + 1);
  std::vector<char*> argv;
  for (const auto& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // The launcher's environment, and its pid: a vfleet service that finds it asks the kernel to
  // stop it (SIGTERM) when this process dies, even by SIGKILL, so that no orphan of a dead launcher
  // keeps a fleet going on its domain (service::InstallStopHandlers).
  const std::string launcher = std::string(service::kLauncherPidVariable) + "=" + std::to_string(getpid());
  std::vector<char*> env;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, launcher.c_str(), std::strlen(service::kLauncherPidVariable) + 1) != 0) env.push_back(*e);
  }
  env.push_back(const_cast<char*>(launcher.c_str()));
  env.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = "cannot start " + spec.argv[0] + ": " + std::strerror(rc);
    return false;
  }
  children_.push_back({spec.name, pid, true});
  return true;
}

// rusage's ru_maxrss of a spawned child can report the parent's image from before exec, so the
// peak is read from /proc while the child runs.
void ProcessGroup::SampleMemory() {
  const auto now = std::chrono::steady_clock::now();
  if (now - sampled_ < std::chrono::milliseconds(200)) return;
  sampled_ = now;
  for (auto& c : children_) {
    if (!c.alive) continue;
    std::FILE* f = std::fopen(("/proc/" + std::to_string(c.pid) + "/status").c_str(), "r");
    if (!f) continue;
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
      long kb = 0;
      if (std::sscanf(line, "VmHWM: %ld kB", &kb) == 1) c.peak_rss_kb = std::max(c.peak_rss_kb, kb);
    }
    std::fclose(f);
  }
}

std::vector<ExitInfo> ProcessGroup::Poll() {
  SampleMemory();
  std::vector<ExitInfo> ended;
  for (auto& c : children_) {
    if (!c.alive) continue;
    ExitInfo info;
    if (Reap(c.pid, false, c.name, info)) {
      info.max_rss_kb = c.peak_rss_kb;
      c.alive = false;
      reaped_.push_back(info);
      ended.push_back(info);
    }
  }
  return ended;
}

bool ProcessGroup::Running(const std::string& name) const {
  for (const auto& c : children_) {
    if (c.name == name && c.alive) return true;
  }
  return false;
}

std::optional<int> ProcessGroup::Pid(const std::string& name) const {
  for (const auto& c : children_) {
    if (c.name == name && c.alive) return static_cast<int>(c.pid);
  }
  return std::nullopt;
}

std::size_t ProcessGroup::running() const {
  std::size_t n = 0;
  for (const auto& c : children_) n += c.alive ? 1 : 0;
  return n;
}

std::optional<ExitInfo> ProcessGroup::WaitFor(const std::string& name, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (auto& c : children_) {
      if (c.name != name || !c.alive) continue;
      ExitInfo info;
      if (Reap(c.pid, false, c.name, info)) {
        info.max_rss_kb = c.peak_rss_kb;
        c.alive = false;
        reaped_.push_back(info);
        return info;
      }
    }
    if (!Running(name) || std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // polling a child's exit: nothing to wait on
  }
}

std::vector<ExitInfo> ProcessGroup::StopAll(std::chrono::milliseconds grace, const std::string& last) {
  std::vector<ExitInfo> ended = Poll();
  SampleMemory();
  // Two rounds: everyone but `last`, then `last` (which hears the others to the end).
  for (const bool last_round : {false, true}) {
    for (auto& c : children_) {
      if (c.alive && (c.name == last) == last_round) kill(c.pid, SIGTERM);
    }
    const auto deadline = std::chrono::steady_clock::now() + grace;
    const auto waiting = [&] {
      return std::any_of(children_.begin(), children_.end(),
                         [&](const Child& c) { return c.alive && (last_round || c.name != last); });
    };
    while (waiting() && std::chrono::steady_clock::now() < deadline) {
      for (auto& e : Poll()) ended.push_back(e);
      if (waiting()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    for (auto& c : children_) {
      if (!c.alive || (!last_round && c.name == last)) continue;
      kill(c.pid, SIGKILL);
      ExitInfo info;
      Reap(c.pid, true, c.name, info);
      info.max_rss_kb = c.peak_rss_kb;
      c.alive = false;
      reaped_.push_back(info);
      info.name += " (killed after " + std::to_string(grace.count()) + " ms grace)";
      ended.push_back(info);
    }
  }
  return ended;
}

}  // namespace vfleet::launch
