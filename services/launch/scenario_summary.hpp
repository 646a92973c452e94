#pragma once
// `vfleet-launch SCENARIO --check`: what a run of the scenario would be, read from the checked
// scenario and the command line, with nothing started (no process, no DDS participant, no file).

#include <string>

#include "common/scenario/scenario.hpp"
#include "services/launch/launcher.hpp"

namespace vfleet::launch {

// Several lines: the clock, the world, each boat with its mission's phases, the obstacles, the
// AIS inputs, the checks, the restart policies, the DDS domain, transport, security and
// discovery, and the processes the launcher would start. `options` and `checked` as CheckOptions
// left them.
std::string DescribeRun(const scenario::Scenario& scenario, const LaunchOptions& options, const CheckedOptions& checked);

}  // namespace vfleet::launch
