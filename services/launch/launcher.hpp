#pragma once
// vfleet-launch's logic: one scenario, each service as its own process on a loopback DDS
// domain; progress while it runs; the run folder and the checks' verdict at the end.

#include <map>
#include <optional>
#include <ostream>
#include <string>

#include "common/scenario/scenario.hpp"
#include "services/common/service_support.hpp"

namespace vfleet::launch {

struct LaunchOptions {
  std::string out_dir;                       // default: out/<scenario name>
  std::string bin_dir;                       // default: the folder of vfleet-launch itself
  std::map<std::string, std::string> bins;   // per-process executable, e.g. "boat-sail1" -> path
  service::DdsOptions dds;                   // the domain defaults to the scenario's, else one per run
  bool domain_given = false;
  bool quiet = false;                        // no progress lines
  double progress_every_s = 2.0;             // wall seconds between progress lines
  bool record = true;                        // vfleet-record writes run.mcap into the run folder
  std::optional<double> duration_s;
  std::string clock;                         // "" or the physics' --clock (already applied to the scenario)
  double start_timeout_s = 30;               // discovery before the run starts anyway (launcher and physics)
  std::string view;                          // "" or where vfleet-view serves the live chart, HOST:PORT
  // Restart policies: the scenario's, with the command line's overrides (main.cpp).
  scenario::SupervisionConfig supervision;
};

// Whether the run needs vfleet-ais broadcast: scripted obstacles or AIS inputs to publish.
bool RunsBroadcaster(const scenario::Scenario& scenario);

// Runs the scenario; returns the exit code: 0 all checks passed, 1 a check failed or the run could
// not be completed (physics gone for good, Ctrl-C), 2 invalid scenario or options. A process
// that dies is restarted by its policy and listed in summary.json's faults: a fault alone does
// not fail the run, the checks judge the mission.
int Launch(const scenario::Scenario& scenario, LaunchOptions options, std::ostream& out);

}  // namespace vfleet::launch
