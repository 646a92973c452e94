// vfleet-shore: the shore-station commander (missions, acknowledgements, fleet commands, status).
#include <CLI/CLI.hpp>

#include <iostream>

#include "common/mission/mission_yaml.hpp"
#include "common/mission/validate_mission.hpp"
#include "common/msgs/names.hpp"
#include "common/scenario/scenario.hpp"
#include "services/common/command_line.hpp"
#include "services/common/service_support.hpp"
#include "services/shore/shore_station.hpp"

namespace {

using vfleet::msgs::FleetCommandKind;

int Report(const std::vector<std::string>& missing) { return missing.empty() ? 0 : 1; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vfleet-shore: the shore station. Pushes missions to boats over DDS, waits for their "
               "acknowledgements, sends fleet commands, shows the fleet."};
  app.require_subcommand(1);
  app.fallthrough();  // the DDS options may come after the subcommand, as launchers write them
  vfleet::service::DdsOptions dds;
  vfleet::service::AddDdsOptions(app, dds);
  double ack_timeout = 30;

  std::string scenario_path;
  auto* run = app.add_subcommand("run", "Push every boat's mission from a scenario, then follow the fleet until the run ends");
  run->add_option("SCENARIO", scenario_path, "Scenario file")->required();
  run->add_option("--ack-timeout", ack_timeout, "Seconds to wait for acknowledgements (default 30)")
      ->check(vfleet::service::Positive());

  std::string id, mission_path;
  auto* push = app.add_subcommand("push", "Push a mission file to one running boat and wait for its answer "
                                          "(exit 0 acknowledged, 1 no answer, 3 refused by the boat); once "
                                          "acknowledged it lingers until the fleet's shore has heard it too (2 "
                                          "to 8 s), which keeps it for the boat's restarts");
  push->add_option("--id", id, "Vehicle id")->required();
  push->add_option("MISSION", mission_path, "Mission file (YAML)")->required();
  push->add_option("--ack-timeout", ack_timeout, "Seconds to wait for the acknowledgement (default 30)")
      ->check(vfleet::service::Positive());
  bool unchecked = false;
  push->add_flag("--unchecked", unchecked, "Send even if the boat's checks would refuse it (to test a boat's own checks)");

  double listen = 2.0;
  auto* status = app.add_subcommand("status", "Print the fleet: boat, mode, phase, mission revision, last seen");
  status->add_option("--listen", listen, "Seconds to listen for statuses (default 2)")->check(vfleet::service::Positive());
  std::string wait_for;
  status->add_option("--wait-for", wait_for, "Return as soon as this boat has reported (within --listen)");

  std::string verb, target = "*", argument;
  auto* command = app.add_subcommand("command", "Send a fleet command: stop, resume, home, abort, or operator NAME; "
                                                "resent until the boats acknowledge it (exit 0 all did, 1 not all)");
  command->add_option("VERB", verb, "stop | resume | home | abort | operator")->required()
      ->check([](const std::string& v) {
        return vfleet::msgs::ParseCommand(v) ? std::string() : "expected stop, resume, home, abort or operator, got '" + v + "'";
      });
  command->add_option("NAME", argument, "For 'operator': the command name transitions wait for");
  command->add_option("--id", target, "Target boat (default '*': every boat heard)");
  double command_timeout = 10;
  command->add_option("--ack-timeout", command_timeout,
                      "Seconds to wait until every targeted boat acknowledges (default 10; resent meanwhile)")
      ->check(vfleet::service::Positive());

  if (const auto exit_status = vfleet::service::ParseCommandLine(app, argc, argv)) return *exit_status;
  // A boat named on the command line must be one that can exist (its id is a key on the wire).
  const auto not_an_id = [](const std::string& given, const char* option) {
    if (vfleet::msgs::ValidBoatId(given)) return false;
    std::cerr << "vfleet-shore " << option << ": '" << given << "' is not a boat id (" << vfleet::msgs::kBoatIdRule
              << ")\n";
    return true;
  };
  if ((*push && not_an_id(id, "push --id")) || (*command && target != "*" && not_an_id(target, "command --id")) ||
      (!wait_for.empty() && not_an_id(wait_for, "status --wait-for"))) {
    return 2;
  }
  vfleet::service::InstallStopHandlers();
  try {
    std::vector<vfleet::msgs::Mission> missions;
    std::vector<std::string> boats;  // whose statuses count, each read in its partition (none: any boat's)
    if (*run) {
      auto scenario = vfleet::scenario::LoadScenario(scenario_path);
      if (!scenario) {
        std::cerr << vfleet::ToString(scenario.errors()) << '\n';
        return 2;
      }
      for (const auto& b : scenario->boats) {
        if (b.mission) missions.push_back(vfleet::msgs::Mission{b.id, 0, *b.mission, {}});
      }
      boats = scenario->BoatIds();
    } else if (*push) {
      auto m = vfleet::mission::ParseMissionFile(
          mission_path, unchecked ? vfleet::mission::Checks::kStructureOnly : vfleet::mission::Checks::kChecked);
      if (!m) {
        std::cerr << vfleet::ToString(m.errors()) << '\n';
        return 2;
      }
      missions.push_back(vfleet::msgs::Mission{id, 0, *m, {}});
      boats = {id};
    } else if (*command && verb == "operator" && argument.empty()) {
      std::cerr << "vfleet-shore command operator: give the command NAME\n";
      return 2;
    } else if (*command && verb != "operator" && !argument.empty()) {
      std::cerr << "vfleet-shore command " << verb << ": takes no NAME (only operator does), got '" << argument
                << "'\n";
      return 2;
    } else if (*command && verb == "operator") {
      // The name an `operator` condition of a mission waits for, held to the same rules.
      vfleet::Errors problems;
      vfleet::mission::CheckName(argument, "command operator NAME", problems);
      if (!problems.empty()) {
        std::cerr << "vfleet-shore " << vfleet::ToString(problems) << " ('" << argument << "')\n";
        return 2;
      }
    }

    auto bus = vfleet::service::MakeBus(dds, "shore", "vfleet-shore");
    if (!bus) return 2;
    // The station of a run logs what it runs on, as every service does; the one-shot verbs print
    // only their answer.
    if (*run) {
      vfleet::service::Log("vfleet-shore", "up on domain " + std::to_string(dds.domain_id) + " (" +
                                               bus->transport_description() + ")");
    }
    if (*command && target != "*") boats = {target};
    vfleet::shore::ShoreStation shore(*bus, vfleet::SystemClock(), boats);
    const auto ack_ms = std::chrono::milliseconds(static_cast<long>(ack_timeout * 1000));
    const auto command_ms = std::chrono::milliseconds(static_cast<long>(command_timeout * 1000));

    if (*status) {
      const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(listen * 1000));
      while (std::chrono::steady_clock::now() < until && !vfleet::service::StopRequested() &&
             !(!wait_for.empty() && shore.fleet().count(wait_for))) {
        shore.Spin(std::chrono::milliseconds(50), nullptr);
      }
      shore.PrintTable(std::cout);
      return 0;
    }
    if (*command) {
      const FleetCommandKind kind = *vfleet::msgs::ParseCommand(verb);
      const auto missing = shore.CommandAcknowledged(target, kind, argument, command_ms, std::cout);
      if (!missing.empty()) {
        std::cerr << "vfleet-shore: not acknowledged within " << command_timeout << " s by:";
        for (const auto& boat : missing) std::cerr << " " << boat;
        std::cerr << "\n";
      }
      return Report(missing);
    }
    std::vector<std::string> ids;
    for (const auto& m : missions) ids.push_back(m.vehicle_id);
    // What the boats already run (their statuses are transient local), so that each new
    // revision is above anything a boat has accepted or refused.
    // (A run's boats are up before its shore station; one started later gets its mission anyway.)
    shore.LearnFleet(ids, std::chrono::milliseconds(*push ? 5000 : 1500), std::chrono::milliseconds(6000));
    std::vector<std::string> adopted, left;
    // A station (re)started for a run takes back what the boats already run: a restarted shore
    // must not send them back to their first phase, nor undo what another shore pushed since.
    if (*run) shore.KeepOthersMissions();
    const auto sent = *run ? shore.Adopt(missions, &adopted, &left) : shore.Push(missions);
    for (const auto& boat : adopted) {
      vfleet::service::Log("vfleet-shore", boat + " already runs its mission: taken back as it is, where it stands");
    }
    for (const auto& boat : left) {
      const auto& st = shore.fleet().at(boat).status;
      vfleet::service::Log("vfleet-shore", boat + " runs mission '" + st.mission_name + "' revision " +
                                               std::to_string(st.mission_revision) +
                                               ", pushed by another shore: left to it, not replaced by the scenario's");
    }
    vfleet::service::Log("vfleet-shore", "pushed " + std::to_string(sent.size()) + " mission(s); waiting for acknowledgements");
    const auto missing = shore.AwaitAcks(sent, ack_ms, std::cout);
    if (*push) {
      if (sent.count(id) == 0) {
        std::cerr << "vfleet-shore: the mission for " << id << " was not sent (the log above says why)\n";
        return 1;
      }
      const auto& fleet = shore.fleet();
      const auto it = fleet.find(id);
      const bool rejected = it != fleet.end() && sent.count(id) && it->second.status.rejected_revision >= sent.at(id);
      // The fleet's own shore keeps an acknowledged mission for the boat's restarts, once it has
      // heard it from this process: let it discover this process first.
      if (!rejected && missing.empty()) shore.HandOver(std::chrono::seconds(2), std::chrono::seconds(8));
      return rejected ? 3 : Report(missing);
    }
    if (!missing.empty() && shore.finished()) {
      // A station restarted late in a run: the boats run their missions, the run is over.
      vfleet::service::Log("vfleet-shore", "the run ended before every boat answered: nothing left to follow");
      return 0;
    }
    while (!vfleet::service::StopRequested() && shore.Spin(std::chrono::milliseconds(200), &std::cout)) {
    }
    if (vfleet::service::StopRequested()) {
      // Told to stop (the run's end, an operator): the answers were reported above; stopping
      // is not a failure of the station.
      vfleet::service::Log("vfleet-shore", "stopped by signal");
      return 0;
    }
    return Report(missing);
  } catch (const vfleet::transport::EndpointRefused& e) {
    std::cerr << "vfleet-shore: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vfleet-shore: " << e.what() << '\n';
    return 1;
  }
}
