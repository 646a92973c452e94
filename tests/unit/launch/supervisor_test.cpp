// The launcher's supervision (services/launch/supervisor.hpp) with real child processes: a
// failure is restarted after its backoff, up to the maximum; a clean exit is not, unless the
// policy says always; every death is a fault; the log of a restarted process keeps its past.
#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "services/launch/supervisor.hpp"

namespace vfleet::launch {
namespace {

std::string TempPath(const std::string& name) {
  return "/tmp/vfleet-supervisor-" + std::to_string(::getpid()) + "-" + name;
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

scenario::RestartPolicy Policy(scenario::Restart restart, int max, double backoff_s) {
  scenario::RestartPolicy p;
  p.restart = restart;
  p.max_restarts = max;
  p.backoff_s = backoff_s;
  p.max_backoff_s = 4 * backoff_s;
  return p;
}

// Polls (a child's exit raises nothing to wait on) until `done` or 20 s.
template <typename Done>
void PollUntil(Supervisor& s, double& sim_t, Done done, std::vector<Supervisor::Changes>& seen) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!done() && std::chrono::steady_clock::now() < until) {
    seen.push_back(s.Poll(sim_t += 1.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

TEST_CASE("a failing process is restarted after its backoff, up to max_restarts, each death a fault", "[launch]") {
  Supervisor s;
  std::string error;
  const std::string log = TempPath("fail.log");
  REQUIRE(s.Start({"flaky", {"/bin/sh", "-c", "echo run; exit 3"}, log}, Policy(scenario::Restart::kOnFailure, 2, 0.05),
                  error));
  double t = 0;
  std::vector<Supervisor::Changes> seen;
  PollUntil(s, t, [&] { return s.GaveUp("flaky"); }, seen);
  REQUIRE(s.GaveUp("flaky"));
  const auto& faults = s.faults();
  REQUIRE(faults.size() == 3);  // the first run and two restarts
  CHECK(faults[0].exit_code == 3);
  CHECK(faults[0].Cause() == "exit status 3");
  CHECK(faults[0].restarted_at_t_s.has_value());
  CHECK(*faults[0].restarted_at_t_s > faults[0].t_s);
  CHECK(faults[1].restarted_at_t_s.has_value());
  CHECK_FALSE(faults[2].restarted_at_t_s.has_value());
  CHECK(faults[2].gave_up);
  CHECK(Read(log) == "run\nrun\nrun\n");  // one log, appended to at each restart
  std::remove(log.c_str());
}

TEST_CASE("a process killed by a signal is a fault, and one that exits 0 has finished and is not restarted", "[launch]") {
  Supervisor s;
  std::string error;
  REQUIRE(s.Start({"victim", {"/bin/sh", "-c", "sleep 30"}, TempPath("victim.log")},
                  Policy(scenario::Restart::kOnFailure, 5, 0.01), error));
  REQUIRE(s.Start({"done", {"/bin/sh", "-c", "exit 0"}, TempPath("done.log")}, Policy(scenario::Restart::kOnFailure, 5, 0.01),
                  error));
  const auto pid = s.Pid("victim");
  REQUIRE(pid.has_value());
  ::kill(*pid, SIGKILL);
  double t = 0;
  std::vector<Supervisor::Changes> seen;
  PollUntil(s, t, [&] { return !s.faults().empty() && s.faults()[0].restarted_at_t_s.has_value(); }, seen);
  REQUIRE(s.faults().size() == 1);
  CHECK(s.faults()[0].process == "victim");
  CHECK(s.faults()[0].exit_code == -SIGKILL);
  CHECK(s.faults()[0].Cause() == "killed by signal 9 (Killed)");
  CHECK(s.Running("victim"));
  CHECK(s.Pid("victim") != pid);
  bool finished = false;
  for (const auto& c : seen) {
    for (const auto& name : c.finished) finished = finished || name == "done";
  }
  CHECK(finished);
  CHECK_FALSE(s.Running("done"));
  s.StopAll(std::chrono::milliseconds(2000));
  CHECK_FALSE(s.Running("victim"));
  std::remove(TempPath("victim.log").c_str());
  std::remove(TempPath("done.log").c_str());
}

TEST_CASE("restart: never leaves a dead process dead, and always restarts even a clean exit", "[launch]") {
  Supervisor s;
  std::string error;
  REQUIRE(s.Start({"once", {"/bin/sh", "-c", "exit 1"}, TempPath("once.log")}, Policy(scenario::Restart::kNever, 5, 0.01),
                  error));
  REQUIRE(s.Start({"again", {"/bin/sh", "-c", "exit 0"}, TempPath("again.log")}, Policy(scenario::Restart::kAlways, 1, 0.01),
                  error));
  double t = 0;
  std::vector<Supervisor::Changes> seen;
  PollUntil(s, t, [&] { return s.GaveUp("once") && s.GaveUp("again"); }, seen);
  int once = 0, again = 0;
  for (const auto& f : s.faults()) {
    once += f.process == "once";
    again += f.process == "again";
  }
  CHECK(once == 1);
  CHECK(again == 2);  // restarted once (max 1), then given up
  std::remove(TempPath("once.log").c_str());
  std::remove(TempPath("again.log").c_str());
}

TEST_CASE("a process that exits 2 (it refused its input) is not restarted, whatever its policy", "[launch]") {
  Supervisor s;
  std::string error;
  REQUIRE(s.Start({"refuses", {"/bin/sh", "-c", "exit 2"}, TempPath("refuses.log")},
                  Policy(scenario::Restart::kAlways, 5, 0.01), error));
  double t = 0;
  std::vector<Supervisor::Changes> seen;
  PollUntil(s, t, [&] { return s.GaveUp("refuses"); }, seen);
  REQUIRE(s.faults().size() == 1);
  CHECK(s.faults()[0].gave_up);
  CHECK_FALSE(s.faults()[0].restarted_at_t_s.has_value());
  CHECK(s.faults()[0].Cause() == "exit status 2 (it refused its input or configuration)");
  std::remove(TempPath("refuses.log").c_str());
}

}  // namespace
}  // namespace vfleet::launch
