// vfleet-boat: one boat's controller (high- and low-level), a process of its own on the bus.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <vector>

#include "common/core/decimal.hpp"
#include "common/msgs/names.hpp"
#include "common/scenario/scenario.hpp"
#include "common/vehicle/controller_tuning.hpp"
#include "services/boat/boat_node.hpp"
#include "services/boat/boat_replay.hpp"
#include "services/common/service_support.hpp"
#include "services/common/command_line.hpp"

namespace {
std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vfleet-boat: one boat's controller. Follows the mission pushed by vfleet-shore over DDS; "
               "answers every VehicleState from vfleet-physics with an ActuatorCommand."};
  vfleet::boat::BoatConfig config;
  std::string kind = "motorboat";
  int wait_ms = 2000;
  vfleet::service::DdsOptions dds;
  app.add_option("--id", config.id, "Vehicle id (1-11 characters), as in the scenario")->required();
  auto* kind_option = app.add_option("--kind", kind, std::string(vfleet::vehicle::kVesselKindNames) + " (default motorboat)")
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
  std::vector<std::string> tuning;
  app.add_option("--controller", tuning,
                 "NAME=VALUE: a low-level controller parameter (repeatable). Motorboat: " +
                     Join(vfleet::vehicle::ControllerParameterNames(vfleet::vehicle::VesselKind::kMotorboat)) +
                     "; sailboat: " + Join(vfleet::vehicle::ControllerParameterNames(vfleet::vehicle::VesselKind::kSailboat)));
  bool no_intent = false;
  app.add_flag("--no-intent", no_intent,
               "Do not tell the other boats the velocity this one steers for (they then predict it along its "
               "velocity; give it to --replay too when the run had it)");
  app.add_option("--contact-range", config.contacts.range_m,
                 "Hear only the contact reports within M metres, from this boat's own contact lists (the "
                 "broadcaster sends them when the scenario sets ais.range_m; vfleet-launch passes it). "
                 "0, the default: every contact. --replay takes the recording's")
      ->type_name("M")
      ->check(vfleet::service::NonNegative(vfleet::scenario::kFarthestM));
  std::string replay;
  app.add_option("--replay", replay,
                 "Re-run this boat's controller offline against the inputs an MCAP recording holds (run.mcap) and "
                 "compare its commands with the recorded ones: exit 0 identical, 1 different (the first step that "
                 "differs is printed), 2 unusable recording. --kind defaults to the recorded boat's");
  vfleet::service::AddDdsOptions(app, dds);
  if (const auto exit_status = vfleet::service::ParseCommandLine(app, argc, argv)) return *exit_status;
  if (!vfleet::msgs::ValidBoatId(config.id)) {
    std::cerr << "vfleet-boat: --id '" << config.id << "' is not a boat id (" << vfleet::msgs::kBoatIdRule << ")\n";
    return 2;
  }
  config.kind = *vfleet::vehicle::ParseVesselKind(kind);
  std::optional<vfleet::boat::RecordedRun> recording;
  if (!replay.empty()) {
    auto read = vfleet::boat::ReadRecordedRun(replay);
    if (!read) {
      std::cerr << "vfleet-boat --replay: " << vfleet::ToString(read.errors()) << "\n";
      return 2;
    }
    recording = std::move(read).value();
  }
  if (recording && kind_option->count() == 0) {
    // The recorded boat's kind; tuning needs it first.
    const auto recorded = vfleet::boat::RecordedKind(*recording, config.id);
    if (!recorded) {
      std::cerr << "vfleet-boat --replay: " << vfleet::ToString(recorded.errors()) << "\n";
      return 2;
    }
    config.kind = *recorded;
  }
  if (!tuning.empty()) {
    vfleet::vehicle::BoatSetup setup = vfleet::vehicle::DefaultBoatSetup(config.kind);
    for (const auto& t : tuning) {
      const auto eq = t.find('=');
      const std::optional<double> value =
          eq == std::string::npos ? std::nullopt : vfleet::ParseDecimal(std::string_view(t).substr(eq + 1));
      if (!value) {
        std::cerr << "vfleet-boat: --controller " << t << ": expected NAME=NUMBER\n";
        return 2;
      }
      if (auto set = vfleet::vehicle::SetControllerParameter(setup, t.substr(0, eq), *value); !set) {
        std::cerr << "vfleet-boat: --controller " << vfleet::ToString(set.errors()) << '\n';
        return 2;
      }
    }
    config.setup = setup;
  }
  if (!home.empty()) {
    if (!std::isfinite(home[0]) || !std::isfinite(home[1])) {
      std::cerr << "vfleet-boat: --home must be two finite numbers X,Y\n";
      return 2;
    }
    config.home = Eigen::Vector2d(home[0], home[1]);
  }
  config.wait_for_step = std::chrono::milliseconds(wait_ms);
  config.share_intent = !no_intent;
  if (recording) return vfleet::boat::ReplayBoat(*recording, config, std::cout);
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
    // The last commands must reach every reader (the recorder may still be taking them in) before
    // this participant goes away.
    const bool stopped = vfleet::service::StopRequested();
    vfleet::service::AwaitLastAcknowledgments(node.who(), node.writers(), stopped, "the boat's last samples");
    vfleet::service::Log(node.who(), stopped ? "stopped by signal" : "run finished");
    return 0;
  } catch (const vfleet::transport::EndpointRefused& e) {
    std::cerr << "vfleet-boat " << config.id << ": " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vfleet-boat " << config.id << ": " << e.what() << '\n';
    return 1;
  }
}
