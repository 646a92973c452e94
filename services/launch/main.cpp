// vfleet-launch: runs a scenario, each service in its own process, and judges it.
#include <CLI/CLI.hpp>

#include <iostream>

#include "services/launch/launcher.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vfleet-launch: runs a scenario (deploy/scenarios/*.yaml): starts vfleet-physics, vfleet-ais, "
               "vfleet-shore and one vfleet-boat per boat as separate processes on a loopback DDS domain, shows "
               "progress, and writes the run folder (logs, states.csv, contacts.csv, events.jsonl, summary.json, "
               "tracks.png). Exit 0 when every check passes, 1 when one fails, 2 on invalid input."};
  std::string path;
  vfleet::launch::LaunchOptions options;
  std::vector<std::string> bins;
  double duration = 0;
  app.add_option("SCENARIO", path, "Scenario file")->required();
  app.add_option("--out", options.out_dir, "Run folder (default out/<scenario name>)");
  app.add_option("--bin-dir", options.bin_dir, "Folder of the service executables (default: next to vfleet-launch)");
  app.add_option("--bin", bins, "PROCESS=PATH: take one process's executable from elsewhere, e.g. "
                                "boat-sail1=build-cyclone/bin/vfleet-boat (processes: physics, ais, shore, boat-ID)");
  app.add_option("--duration", duration, "Simulated seconds (default: the scenario's)");
  app.add_flag("--quiet", options.quiet, "No progress lines");
  vfleet::service::AddDdsOptions(app, options.dds,
                                 "DDS domain id (default: the scenario's, else a free one of 20..99; "
                                 "refused if another vfleet-launch of this host runs on it)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  options.domain_given = app.get_option("--domain")->count() > 0;
  for (const auto& b : bins) {
    const auto eq = b.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == b.size()) {
      std::cerr << "vfleet-launch: --bin expects PROCESS=PATH, got '" << b << "'\n";
      return 2;
    }
    options.bins[b.substr(0, eq)] = b.substr(eq + 1);
  }
  if (duration > 0) options.duration_s = duration;
  auto scenario = vfleet::scenario::LoadScenario(path);
  if (!scenario) {
    std::cerr << vfleet::ToString(scenario.errors()) << '\n';
    return 2;
  }
  vfleet::service::InstallStopHandlers();
  try {
    return vfleet::launch::Launch(*scenario, options, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "vfleet-launch: " << e.what() << '\n';
    return 1;
  }
}
