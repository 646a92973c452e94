#include "services/ais_broadcast/broadcast_command.hpp"

#include <iostream>

#include "services/ais_broadcast/broadcaster.hpp"

namespace vfleet::ais_broadcast {

CLI::App* AddBroadcastCommand(CLI::App& app, BroadcastOptions& options) {
  auto* cmd = app.add_subcommand(
      "broadcast",
      "Publish the contacts of a scenario over DDS, one list per simulation step: its scripted "
      "obstacles, the fleet's boats (as AIS class B would report them), and real traffic from the "
      "scenario's NMEA files and UDP port (127.0.0.1).");
  cmd->add_option("SCENARIO", options.scenario_path, "Scenario file")->required();
  cmd->add_option("--source-id", options.source_id, "This broadcaster's id on the wire (default 'ais')");
  service::AddDdsOptions(*cmd, options.dds);
  return cmd;
}

int RunBroadcast(const BroadcastOptions& options) {
  auto scenario = scenario::LoadScenario(options.scenario_path);
  if (!scenario) {
    std::cerr << ToString(scenario.errors()) << '\n';
    return 2;
  }
  if (options.source_id.empty() || options.source_id.size() > msgs::kMaxIdLength) {
    std::cerr << "vfleet-ais broadcast: --source-id must be 1 to 11 characters\n";
    return 2;
  }
  service::InstallStopHandlers();
  auto bus = service::MakeBus(options.dds, "ais", "vfleet-ais");
  if (!bus) return 2;
  Broadcaster broadcaster(*scenario, *bus, options.source_id);
  std::string error;
  if (!broadcaster.Open(error)) {
    std::cerr << "vfleet-ais broadcast: " << error << '\n';
    return 2;
  }
  service::Log(broadcaster.who(), "broadcasting " + std::to_string(scenario->obstacles.size()) + " scripted obstacles on domain " +
                                      std::to_string(options.dds.domain_id) + " (" + bus->transport_description() + ")");
  while (!service::StopRequested() && broadcaster.Spin(std::chrono::milliseconds(100))) {
  }
  // The last lists must reach every reader (the recorder may still be taking them in) before
  // this participant goes away, as a boat's last commands.
  const bool stopped = service::StopRequested();
  service::AwaitLastAcknowledgments(broadcaster.who(), broadcaster.writers(), stopped, "the last contact lists");
  service::Log(broadcaster.who(), stopped ? "stopped by signal" : "run finished");
  return 0;
}

}  // namespace vfleet::ais_broadcast
