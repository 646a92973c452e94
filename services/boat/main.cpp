// vfleet-boat: one boat's controller (high- and low-level), a process of its own on the bus.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <vector>

#include "services/boat/boat_node.hpp"
#include "services/common/service_support.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vfleet-boat: one boat's controller. Follows the mission pushed by vfleet-shore over DDS; "
               "answers every VehicleState from vfleet-physics with an ActuatorCommand."};
  vfleet::boat::BoatConfig config;
  std::string kind = "motorboat";
  int wait_ms = 2000;
  vfleet::service::DdsOptions dds;
  app.add_option("--id", config.id, "Vehicle id (1-11 characters), as in the scenario")->required();
  app.add_option("--kind", kind, std::string(vfleet::vehicle::kVesselKindNames) + " (default motorboat)")
      ->check([](const std::string& v) {
        return vfleet::vehicle::ParseVesselKind(v) ? std::string() : "expected sailboat or motorboat, got '" + v + "'";
      });
  app.add_option("--step-wait-ms", wait_ms, "Longest wait for a step's contacts and fleet states (default 2000)")
      ->check(CLI::Range(0, 60000));
  std::vector<double> home;
  app.add_option("--home", home, "Home, X,Y in metres in the local frame, where 'return home' leads "
                                 "(default: the first position heard)")
      ->expected(2)
      ->delimiter(',');
  vfleet::service::AddDdsOptions(app, dds);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (config.id.empty() || config.id.size() > vfleet::msgs::kMaxIdLength) {
    std::cerr << "vfleet-boat: --id must be 1 to 11 characters\n";
    return 2;
  }
  config.kind = *vfleet::vehicle::ParseVesselKind(kind);
  if (!home.empty()) {
    if (!std::isfinite(home[0]) || !std::isfinite(home[1])) {
      std::cerr << "vfleet-boat: --home must be two finite numbers X,Y\n";
      return 2;
    }
    config.home = Eigen::Vector2d(home[0], home[1]);
  }
  config.wait_for_step = std::chrono::milliseconds(wait_ms);
  vfleet::service::InstallStopHandlers();
  try {
    auto bus = vfleet::service::MakeBus(dds, "boat-" + config.id, "vfleet-boat");
    if (!bus) return 2;
    vfleet::boat::BoatNode node(config, *bus);
    vfleet::service::Log(node.who(), kind + " up on domain " + std::to_string(dds.domain_id) + " (" +
                                         bus->transport_description() + ")");
    while (!vfleet::service::StopRequested() && node.Spin(std::chrono::milliseconds(100))) {
    }
    if (!node.refusal().empty()) {
      std::cerr << "vfleet-boat: refusing to run: " << node.refusal() << '\n';
      return 2;
    }
    vfleet::service::Log(node.who(), vfleet::service::StopRequested() ? "stopped by signal" : "run finished");
    return 0;
  } catch (const vfleet::transport::EndpointRefused& e) {
    std::cerr << "vfleet-boat " << config.id << ": " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vfleet-boat " << config.id << ": " << e.what() << '\n';
    return 1;
  }
}
