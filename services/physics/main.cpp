// vfleet-physics: the sea. Integrates every boat of a scenario from its commands; publishes the
// clock, the wind, the states and collision events.
#include <CLI/CLI.hpp>

#include <iostream>

#include "common/scenario/scenario.hpp"
#include "services/common/service_support.hpp"
#include "services/physics/physics_node.hpp"
#include "services/common/command_line.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vfleet-physics: the simulated sea for a scenario's boats (see deploy/scenarios/)."};
  std::string scenario_path;
  vfleet::physics::PhysicsOptions options;
  double duration = 0;
  vfleet::service::DdsOptions dds;
  app.add_option("SCENARIO", scenario_path, "Scenario file (YAML)")->required();
  app.add_option("--start-timeout", options.start_timeout_s, "Seconds to wait for boats and mission acks (default 30)")
      ->check(vfleet::service::Positive());
  app.add_flag("--expect-contacts", options.expect_contacts, "A contact broadcaster runs: wait for it every lock-step");
  app.add_option("--duration", duration, "Simulated seconds (default: the scenario's)")
      ->check(vfleet::service::Positive(vfleet::scenario::kLongestRunS));
  app.add_option("--expect-readers", options.expect_readers,
                 "Wait (within --start-timeout) until this many processes read the states (default 0)");
  std::string clock;
  app.add_option("--clock", clock, "lockstep, realtime or scaled:SPEED in place of the scenario's clock");
  vfleet::service::AddDdsOptions(app, dds);
  if (const auto exit_status = vfleet::service::ParseCommandLine(app, argc, argv)) return *exit_status;
  auto scenario = vfleet::scenario::LoadScenario(scenario_path);
  if (!scenario) {
    std::cerr << vfleet::ToString(scenario.errors()) << '\n';
    return 2;
  }
  if (app.count("--duration") > 0) options.duration_s = duration;
  if (!clock.empty()) {
    if (auto ok = vfleet::scenario::OverrideClock(scenario.value().clock, clock); !ok) {
      std::cerr << "vfleet-physics: " << vfleet::ToString(ok.errors()) << '\n';
      return 2;
    }
  }
  if (options.duration_s) {
    if (auto ok = vfleet::scenario::CheckDuration(scenario->clock, *options.duration_s); !ok) {
      std::cerr << "vfleet-physics: " << vfleet::ToString(ok.errors()) << '\n';
      return 2;
    }
  }
  vfleet::service::InstallStopHandlers();
  try {
    auto bus = vfleet::service::MakeBus(dds, "physics", "vfleet-physics");
    if (!bus) return 2;
    vfleet::physics::PhysicsNode node(*scenario, options, *bus);
    vfleet::service::Log(node.who(), "up on domain " + std::to_string(dds.domain_id) + " (" + bus->transport_description() + ")");
    const auto stats = node.Run([] { return vfleet::service::StopRequested(); });
    vfleet::service::Log(node.who(), std::to_string(stats.steps) + " steps in " + std::to_string(stats.wall_s) + " s wall");
    return 0;
  } catch (const vfleet::transport::EndpointRefused& e) {
    std::cerr << "vfleet-physics: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vfleet-physics: " << e.what() << '\n';
    return 1;
  }
}
