#pragma once
// `vfleet-ais broadcast SCENARIO`: the subcommand that runs the Broadcaster on the bus.

#include <CLI/CLI.hpp>

#include <string>

#include "services/common/service_support.hpp"

namespace vfleet::ais_broadcast {

struct BroadcastOptions {
  std::string scenario_path;
  std::string source_id = "ais";
  service::DdsOptions dds;
};

CLI::App* AddBroadcastCommand(CLI::App& app, BroadcastOptions& options);
int RunBroadcast(const BroadcastOptions& options);

}  // namespace vfleet::ais_broadcast
