// vfleet-launch: runs a scenario, each service in its own process, and judges it.
#include <CLI/CLI.hpp>

#include <iostream>

#include "common/scenario/scenario.hpp"
#include "services/launch/launcher.hpp"
#include "services/launch/scenario_summary.hpp"
#include "services/common/command_line.hpp"
#include "services/common/service_support.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vfleet-launch: runs a scenario (deploy/scenarios/*.yaml): starts vfleet-physics, vfleet-ais, "
               "vfleet-shore and one vfleet-boat per boat as separate processes on a loopback DDS domain, shows "
               "progress, restarts a process that dies (its restart policy: --restart, the scenario's supervision), "
               "and writes the run folder (logs, states.csv, contacts.csv, events.jsonl, summary.json with the "
               "faults, tracks.png). Exit 0 when every check passes, 1 when one fails or the run cannot be "
               "completed, 2 on invalid input (also when a process of the run refuses its own: the run is stopped)."};
  std::string path;
  vfleet::launch::LaunchOptions options;
  std::vector<std::string> bins;
  double duration = 0;
  app.add_option("SCENARIO", path, "Scenario file")->required();
  app.add_option("--out", options.out_dir, "Run folder (default out/<scenario name>)");
  app.add_option("--bin-dir", options.bin_dir, "Folder of the service executables (default: next to vfleet-launch)");
  app.add_option("--bin", bins, "PROCESS=PATH: take one process's executable from elsewhere, e.g. "
                                "boat-sail1=build-cyclone/bin/vfleet-boat (processes: physics, ais, shore, record, view, boat-ID, and discovery: "
                                "the --discovery-server program, by default fast-discovery-server from the PATH)");
  app.add_option("--duration", duration, "Simulated seconds (default: the scenario's)")
      ->check(vfleet::service::Positive(vfleet::scenario::kLongestRunS));
  app.add_option("--clock", options.clock, "lockstep, realtime or scaled:SPEED in place of the scenario's clock");
  app.add_option("--start-timeout", options.start_timeout_s,
                 "Seconds to wait for every process to be discovered before the run starts anyway "
                 "(default 30 plus 1 a boat: a 100-boat fleet takes about 70 s to discover itself on one host)")
      ->check(vfleet::service::FiniteIn(1.0, 3600.0));
  app.add_option("--view", options.view,
                 "Serve the fleet's live chart (vfleet-view) at HOST:PORT, by default 127.0.0.1:8080; prints its URL")
      ->expected(0, 1)
      ->default_str("127.0.0.1:8080");
  app.add_flag("--quiet", options.quiet, "No progress lines");
  bool check_only = false;
  app.add_flag("--check", check_only,
               "Check the scenario, its missions and the options, print what the run would be, and exit (0 valid, 2 "
               "not): nothing is started");
  bool no_record = false;
  app.add_flag("--no-record", no_record, "Do not record the run's DDS traffic to run.mcap (vfleet-record)");
  app.add_option("--progress-every", options.progress_every_s, "Wall seconds between progress lines (default 2)")
      ->check(vfleet::service::FiniteIn(0.05, 3600.0));
  std::string restart;
  std::vector<std::string> restart_of;
  int max_restarts = -1;
  app.add_option("--restart", restart,
                 "Restart policy of every process: never, on-failure or always (default: the scenario's "
                 "supervision.restart, else on-failure)");
  app.add_option("--restart-of", restart_of, "PROCESS=POLICY: one process's restart policy, e.g. physics=never");
  app.add_option("--max-restarts", max_restarts, "Restarts allowed per process (default: the scenario's, else 5)")
      ->check(CLI::Range(0, 1000));
  vfleet::service::AddDdsOptions(app, options.dds,
                                 "DDS domain id (default: the scenario's, else a free one of 20..99; "
                                 "refused if another vfleet-launch of this host runs on it)");
  if (const auto exit_status = vfleet::service::ParseCommandLine(app, argc, argv)) return *exit_status;
  options.domain_given = app.get_option("--domain")->count() > 0;
  options.record = !no_record;
  for (const auto& b : bins) {
    const auto eq = b.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == b.size()) {
      std::cerr << "vfleet-launch: --bin expects PROCESS=PATH, got '" << b << "'\n";
      return 2;
    }
    options.bins[b.substr(0, eq)] = b.substr(eq + 1);
  }
  if (app.count("--duration") > 0) options.duration_s = duration;
  auto scenario = vfleet::scenario::LoadScenario(path);
  if (!scenario) {
    std::cerr << vfleet::ToString(scenario.errors()) << '\n';
    return 2;
  }
  if (app.count("--start-timeout") == 0) options.start_timeout_s = vfleet::launch::DefaultStartTimeout(*scenario);
  if (!options.clock.empty()) {
    if (auto ok = vfleet::scenario::OverrideClock(scenario.value().clock, options.clock); !ok) {
      std::cerr << "vfleet-launch: " << vfleet::ToString(ok.errors()) << '\n';
      return 2;
    }
  }
  if (options.duration_s) {
    if (auto ok = vfleet::scenario::CheckDuration(scenario->clock, *options.duration_s); !ok) {
      std::cerr << "vfleet-launch: " << vfleet::ToString(ok.errors()) << '\n';
      return 2;
    }
  }
  if (app.get_option("--view")->count() > 0 && options.view.empty()) options.view = "127.0.0.1:8080";
  if (std::string why; !options.view.empty() && !vfleet::service::ParseListenAddress(options.view, why)) {
    std::cerr << "vfleet-launch: --view: " << why
              << (options.view.find(':') == std::string::npos ? " (give the scenario before a bare --view)" : "") << "\n";
    return 2;
  }
  // The command line over the scenario's supervision: a policy for all, then per process.
  options.supervision = scenario->supervision;
  auto& sup = options.supervision;
  const auto parse_policy = [](const std::string& text, vfleet::scenario::Restart& out) {
    if (auto p = vfleet::scenario::ParseRestart(text)) {
      out = *p;
      return true;
    }
    std::cerr << "vfleet-launch: restart policy must be never, on-failure or always, got '" << text << "'\n";
    return false;
  };
  if (!restart.empty()) {
    if (!parse_policy(restart, sup.defaults.restart)) return 2;
    for (auto& [process, p] : sup.processes) p.restart = sup.defaults.restart;
  }
  if (max_restarts >= 0) {
    sup.defaults.max_restarts = max_restarts;
    for (auto& [process, p] : sup.processes) p.max_restarts = max_restarts;
  }
  for (const auto& r : restart_of) {
    const auto eq = r.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "vfleet-launch: --restart-of expects PROCESS=POLICY, got '" << r << "'\n";
      return 2;
    }
    const std::string process = r.substr(0, eq);
    const bool known = process == "physics" || process == "ais" || process == "shore" || process == "view" ||
                       (process.rfind("boat-", 0) == 0 && scenario->FindBoat(process.substr(5)));
    if (!known) {
      std::cerr << "vfleet-launch: --restart-of " << r << ": scenario '" << scenario->name
                << "' has no process of that name (physics, ais, shore, view, boat-ID)\n";
      return 2;
    }
    auto it = sup.processes.emplace(process, sup.defaults).first;
    if (!parse_policy(r.substr(eq + 1), it->second.restart)) return 2;
  }
  if (check_only) {
    vfleet::launch::CheckedOptions checked;
    if (!vfleet::launch::CheckOptions(*scenario, options, checked, std::cerr)) return 2;
    std::cout << vfleet::launch::DescribeRun(*scenario, options, checked);
    return 0;
  }
  vfleet::service::InstallStopHandlers();
  try {
    return vfleet::launch::Launch(*scenario, options, std::cout);
  } catch (const vfleet::transport::EndpointRefused& e) {
    std::cerr << "vfleet-launch: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vfleet-launch: " << e.what() << '\n';
    return 1;
  }
}
