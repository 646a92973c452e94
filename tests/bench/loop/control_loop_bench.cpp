// Control-loop latency: a FleetState published "by physics" -> the ActuatorCommand for that
// step back, through a real vfleet-boat process running a mission (field evaluation, high- and
// low-level control included). Prints p50/p90/p99/max in microseconds over N round trips after a
// warm-up. The raw Fast DDS ping-pong baseline with the same QoS is vfleet-bench-ddsping; the
// benchmark script runs both and prints the ratio.
//
//   vfleet-bench-loop [--boat PATH] [--domain N] [--round-trips N] [--kind motorboat|sailboat]
//   (with VFLEET_SECURITY=DIR: the same, every participant secure)

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "common/transport/bus.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// The line-following field with live contacts a fleet boat typically runs.
constexpr const char* kMission =
    "name: bench\n"
    "phases:\n"
    "  - name: run\n"
    "    field: {project_wind: {of: {add: [{rotate: {deg: 30, of: {add: [attract_line, go_x]}}}, "
    "{repel_contacts: {k: 50, range_m: 60}}]}}}\n";

pid_t Spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) {
    std::fprintf(stderr, "vfleet-bench-loop: cannot start %s: %s\n", args[0], std::strerror(errno));
    return 0;
  }
  return pid;
}

void Stop(pid_t pid) {
  kill(pid, SIGTERM);
  waitpid(pid, nullptr, 0);
}

}  // namespace

int main(int argc, char** argv) {
  std::string boat_path = "build/bin/vfleet-boat", kind = "motorboat";
  int domain = 181, round_trips = 20000, warmup = 1000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--boat") boat_path = argv[i + 1];
    else if (key == "--domain") domain = std::atoi(argv[i + 1]);
    else if (key == "--round-trips") round_trips = std::atoi(argv[i + 1]);
    else if (key == "--kind") kind = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: vfleet-bench-loop [--boat PATH] [--domain N] [--round-trips N] [--kind K]\n");
      return 2;
    }
  }
  // This process is physics (states, wind, the commands back), one participant; the mission comes
  // from a real `vfleet-shore push` next to the boat's program, as a fleet has it. (Cyclone DDS
  // takes one configuration per domain in a process, and each secure role has its own.) With
  // $VFLEET_SECURITY (a keystore with shore, physics and boat-b1) all three are secure: the boat
  // and the shore inherit the environment.
  vfleet::transport::BusOptions options;
  options.domain_id = domain;
  options.participant_name = "physics";
  if (const char* keystore = std::getenv("VFLEET_SECURITY")) options.security_dir = keystore;
  auto bus_result = vfleet::transport::CreateBus(options);
  if (!bus_result) {
    std::fprintf(stderr, "vfleet-bench-loop: %s\n", vfleet::ToString(bus_result.errors()).c_str());
    return 2;
  }
  auto& bus = *bus_result.value();
  auto states = vfleet::transport::MakeWriter(bus, vfleet::transport::kFleetStateTopic);
  auto wind = vfleet::transport::MakeWriter(bus, vfleet::transport::kWindTopic);
  auto commands = vfleet::transport::MakeReader(bus, vfleet::transport::CommandTopicOf("b1"));

  const std::string domain_text = std::to_string(domain);
  const pid_t pid = Spawn({boat_path, "--id", "b1", "--kind", kind, "--domain", domain_text});
  if (pid == 0) return 1;
  (void)wind->Write(vfleet::msgs::Wind{0, 1.57, 4.0});
  // The boat up and matched both ways before its mission: then the shore's acknowledgement
  // means the first state will be answered.
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while ((states->matched_readers() == 0 || commands->matched_writers() == 0) && Clock::now() < deadline) {
    bus.Wait(std::chrono::milliseconds(50));
  }
  char mission_path[] = "/tmp/vfleet-bench-loop-XXXXXX.yaml";
  const int fd = mkstemps(mission_path, 5);
  const bool written = fd >= 0 && write(fd, kMission, std::strlen(kMission)) == static_cast<ssize_t>(std::strlen(kMission));
  if (fd >= 0) close(fd);
  const std::string boat_dir = boat_path.find('/') == std::string::npos ? "." : boat_path.substr(0, boat_path.rfind('/'));
  const pid_t shore = written ? Spawn({boat_dir + "/vfleet-shore", "push", "--id", "b1", "--domain", domain_text,
                                       "--ack-timeout", "30", mission_path})
                              : 0;
  int shore_status = -1;
  if (shore != 0) waitpid(shore, &shore_status, 0);
  std::remove(mission_path);
  if (shore == 0 || !WIFEXITED(shore_status) || WEXITSTATUS(shore_status) != 0) {
    std::fprintf(stderr, "vfleet-bench-loop: the boat did not acknowledge its mission (vfleet-shore push failed)\n");
    Stop(pid);
    return 1;
  }
  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<std::size_t>(round_trips));
  int lost = 0;
  vfleet::msgs::VehicleState s;
  s.vehicle_id = "b1";
  s.fleet_count = 1;
  s.kind = vfleet::vehicle::ParseVesselKind(kind).value_or(vfleet::vehicle::VesselKind::kMotorboat);
  for (int k = 0; k < warmup + round_trips; ++k) {
    s.step = static_cast<std::uint64_t>(k);
    s.stamp_ns = s.step * 100'000'000ULL;
    s.x_m = 0.5 * k;
    s.y_m = 3.0 * std::sin(0.01 * k);
    s.surge_mps = 1.0;
    vfleet::msgs::FleetState fleet;  // what physics sends the boats: the whole fleet, here of one
    fleet.stamp_ns = s.stamp_ns;
    fleet.step = s.step;
    fleet.states.push_back(s);
    const auto t0 = Clock::now();
    (void)states->Write(fleet);
    bool answered = false;
    while (!answered) {
      if (!bus.Wait(std::chrono::seconds(2))) break;
      for (const auto& c : commands->Take()) answered = answered || c.step == s.step;
    }
    const auto t1 = Clock::now();
    if (!answered) {
      ++lost;
      continue;
    }
    if (k >= warmup) rtt_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  Stop(pid);
  std::printf("vfleet-bench-loop: physics -> vfleet-boat (%s, mission with live contacts) -> physics\n", kind.c_str());
  std::printf("  transport: %s\n", bus.transport_description().c_str());
  std::printf("  domain %d, %zu round trips after %d warm-up, %d lost\n", domain, rtt_us.size(), warmup, lost);
  if (rtt_us.empty()) return 1;
  std::printf("  RTT us: p50 %.1f  p90 %.1f  p99 %.1f  max %.1f\n", Percentile(rtt_us, 0.50), Percentile(rtt_us, 0.90),
              Percentile(rtt_us, 0.99), Percentile(rtt_us, 1.0));
  return 0;
}
