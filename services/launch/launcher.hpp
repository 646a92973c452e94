#pragma once
// vfleet-launch's logic: one scenario, each service as its own process on a loopback DDS
// domain; progress while it runs; the run folder and the checks' verdict at the end.

#include <map>
#include <optional>
#include <ostream>
#include <string>

#include "common/scenario/scenario.hpp"
#include "common/transport/discovery_server.hpp"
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
  double start_timeout_s = 30;               // discovery before the run starts anyway (launcher, physics, shore)
  std::string view;                          // "" or where vfleet-view serves the live chart, HOST:PORT
  // Restart policies: the scenario's, with the command line's overrides (main.cpp).
  scenario::SupervisionConfig supervision;
};

// The domains a run takes when neither --domain nor the scenario names one, the first free (each
// run its own: transport::DomainClaim). The tests' fixed and claimed domains are 100 and above.
inline constexpr int kFirstDefaultDomain = 20;
inline constexpr int kLastDefaultDomain = 99;

// How long a run waits by default for its processes to discover each other: 30 s, and 1 s more a
// boat, since discovery grows faster than the fleet (about 70 s for 100 boats on one host).
inline double DefaultStartTimeout(const scenario::Scenario& s) { return 30.0 + static_cast<double>(s.boats.size()); }

// Whether the run needs vfleet-ais broadcast: scripted obstacles or AIS inputs to publish.
bool RunsBroadcaster(const scenario::Scenario& scenario);

// Everything the launcher checks of the options before it starts anything, for a run and for
// --check alike: the --bin process names, every identity of the keystore (--security or
// $VFLEET_SECURITY) and its DDS vendor, the discovery server (--discovery-server or
// $VFLEET_DISCOVERY_SERVER: its address, vendor and program), the DDS profile's transport
// (transport::CheckTransport). Fills in the defaults (the run folder, the executables' folder, the
// scenario's domain, the two variables) and `checked`; false, having said why on `out`.
struct CheckedOptions {
  std::optional<transport::DiscoveryServer> discovery_server;  // the one this launcher runs
  std::string discovery_program;                               // its executable
  std::string transport;                                       // the verified transport, described
};
bool CheckOptions(const scenario::Scenario& scenario, LaunchOptions& options, CheckedOptions& checked,
                  std::ostream& out);

// Runs the scenario; returns the exit code: 0 all checks passed, 1 a check failed or the run could
// not be completed (physics gone for good, Ctrl-C), 2 invalid scenario or options. A process
// that dies is restarted by its policy and listed in summary.json's faults: a fault alone does
// not fail the run, the checks judge the mission.
int Launch(const scenario::Scenario& scenario, LaunchOptions options, std::ostream& out);

}  // namespace vfleet::launch
