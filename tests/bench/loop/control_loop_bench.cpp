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

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "common/field/yaml_codec.hpp"
#include "common/transport/bus.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// The line-following field with live contacts a fleet boat typically runs.
vfleet::msgs::Mission MissionFor(const std::string& id) {
  vfleet::msgs::Mission m;
  m.vehicle_id = id;
  m.revision = 1;
  m.spec.name = "bench";
  vfleet::mission::PhaseSpec p;
  p.name = "run";
  p.field = vfleet::field::ParseFieldYaml(
      "{project_wind: {of: {add: [{rotate: {deg: 30, of: {add: [attract_line, go_x]}}}, {repel_contacts: {k: 50, range_m: 60}}]}}}").value();
  m.spec.phases.push_back(p);
  return m;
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
  // Two participants, as a fleet has them: "physics" (states, wind, the commands back) and
  // "shore" (the mission, the acknowledgement). With $VFLEET_SECURITY (a keystore with shore,
  // physics and boat-b1) both are secure, and so is the boat, which inherits the environment.
  const char* keystore = std::getenv("VFLEET_SECURITY");
  const auto make_bus = [&](const char* role) {
    vfleet::transport::BusOptions options;
    options.domain_id = domain;
    options.participant_name = role;
    if (keystore != nullptr) options.security_dir = keystore;
    return vfleet::transport::CreateBus(options);
  };
  auto bus_result = make_bus("physics");
  auto shore_result = make_bus("shore");
  if (!bus_result || !shore_result) {
    std::fprintf(stderr, "vfleet-bench-loop: %s\n",
                 vfleet::ToString(!bus_result ? bus_result.errors() : shore_result.errors()).c_str());
    return 2;
  }
  auto& bus = *bus_result.value();
  auto& shore = *shore_result.value();
  auto states = vfleet::transport::MakeWriter(bus, vfleet::transport::kFleetStateTopic);
  auto missions = vfleet::transport::MakeWriter(shore, vfleet::transport::kMissionTopic);
  auto wind = vfleet::transport::MakeWriter(bus, vfleet::transport::kWindTopic);
  auto commands = vfleet::transport::MakeReader(bus, vfleet::transport::CommandTopicOf("b1"));
  auto status = vfleet::transport::MakeReader(shore, vfleet::transport::kBoatStatusTopic);

  const std::string domain_text = std::to_string(domain);
  std::vector<const char*> args{boat_path.c_str(), "--id", "b1", "--kind", kind.c_str(), "--domain", domain_text.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, boat_path.c_str(), nullptr, nullptr, const_cast<char**>(args.data()), environ) != 0) {
    std::fprintf(stderr, "vfleet-bench-loop: cannot start %s: %s\n", boat_path.c_str(), std::strerror(errno));
    return 1;
  }
  (void)missions->Write(MissionFor("b1"));
  (void)wind->Write(vfleet::msgs::Wind{0, 1.57, 4.0});
  // Wait for the boat to acknowledge its mission (and so to be matched both ways).
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  bool acked = false;
  while (!acked && Clock::now() < deadline) {
    shore.Wait(std::chrono::milliseconds(50));
    for (const auto& s : status->Take()) acked = acked || s.mission_revision == 1;
  }
  if (!acked) {
    std::fprintf(stderr, "vfleet-bench-loop: the boat did not acknowledge its mission within 30 s\n");
    kill(pid, SIGTERM);
    waitpid(pid, nullptr, 0);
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
  kill(pid, SIGTERM);
  waitpid(pid, nullptr, 0);
  std::printf("vfleet-bench-loop: physics -> vfleet-boat (%s, mission with live contacts) -> physics\n", kind.c_str());
  std::printf("  transport: %s\n", bus.transport_description().c_str());
  std::printf("  domain %d, %zu round trips after %d warm-up, %d lost\n", domain, rtt_us.size(), warmup, lost);
  if (rtt_us.empty()) return 1;
  std::printf("  RTT us: p50 %.1f  p90 %.1f  p99 %.1f  max %.1f\n", Percentile(rtt_us, 0.50), Percentile(rtt_us, 0.90),
              Percentile(rtt_us, 0.99), Percentile(rtt_us, 1.0));
  return 0;
}
