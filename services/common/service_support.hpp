#pragma once
// What every vfleet service main() shares: the DDS options on the command line, creating the
// verified bus (exit 2 with the reason when the transport is not loopback-only), stop on
// SIGINT/SIGTERM, and timestamped log lines.

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/transport/bus.hpp"
#include "common/transport/partition_readers.hpp"
#include "common/transport/raw_bus.hpp"

namespace vfleet::service {

struct DdsOptions {
  int domain_id = 0;
  std::string profile;
  bool lan = false;
  std::string security;   // a vfleet-keys keystore ("": $VFLEET_SECURITY, else none)
  std::string identity;   // the role to hold ("": the program's own)
  bool insecure = false;  // a LAN profile in the clear, on purpose
  std::string discovery_server;  // ADDR:PORT of a Fast DDS discovery server ("": $VFLEET_DISCOVERY_SERVER, else none)
};

// Adds --domain, --dds-profile, --lan, --security, --identity, --insecure and --discovery-server
// to a CLI11 app.
void AddDdsOptions(CLI::App& app, DdsOptions& options,
                   const std::string& domain_help = "DDS domain id of the fleet to join (default 0; "
                                                    "vfleet-launch prints its run's)");

// Creates the bus or prints why not (to stderr, prefixed with the program name) and returns null.
std::unique_ptr<transport::Bus> MakeBus(const DdsOptions& options, const std::string& participant_name,
                                        const std::string& program);

// The same, as a participant of raw (CDR bytes) endpoints: recorder and replayer.
std::unique_ptr<transport::RawBus> MakeRawBus(const DdsOptions& options, const std::string& participant_name,
                                              const std::string& program);
transport::BusOptions ToBusOptions(const DdsOptions& options, const std::string& participant_name);

// Installs SIGINT/SIGTERM handlers; StopRequested() turns true on the first signal. A process
// that vfleet-launch started itself (its parent's pid in $VFLEET_LAUNCHER_PID) also gets a
// SIGTERM when the launcher dies, however it dies, so that no orphan goes on with its fleet.
void InstallStopHandlers();
inline constexpr const char* kLauncherPidVariable = "VFLEET_LAUNCHER_PID";
bool StopRequested() noexcept;

// "[vfleet-boat sail1] message" on stderr, with wall-clock time.
void Log(const std::string& who, const std::string& message);

// For transport::PartitionReaders: logs the first five samples dropped for naming another writer
// than their partition's ("dropped a status for 'm1' written in m2's partition", "dropped a
// contact list for 'm1' written in the default partition").
template <typename T>
typename transport::PartitionReaders<T>::OnForeign LogForeign(const std::string& who, const std::string& what) {
  return [who, what](const T& sample, const std::string& partition, std::uint64_t dropped) {
    if (dropped > 5) return;
    const std::string& key = transport::PartitionKeyOf(sample);
    Log(who, "dropped " + what + " for " + (key.empty() ? std::string("no one") : "'" + key + "'") + " written in " +
                 (partition.empty() ? std::string("the default partition") : partition + "'s partition"));
  };
}

// Before a process ends: waits until every reader has acknowledged what `writers` sent, a second
// in all, 300 ms for a process told to stop (`stopped`: it is gone within a second), and logs as
// `who` when one did not ("not every reader acknowledged " + `what`). A reader still taking
// samples in (a recorder on a busy host) would lose the unacknowledged ones once this
// participant goes away. A reader whose process died stays matched until its participant's
// lease runs out and never answers: hence the bound. Whether all were acknowledged.
bool AwaitLastAcknowledgments(const std::string& who, const std::vector<transport::WriterBase*>& writers, bool stopped,
                              const std::string& what);

// Seconds as logs write them: "12.3".
std::string Seconds(double t);

// Where a server listens: "HOST:PORT" (an IPv6 host in brackets), the port from 0 (any free one)
// to 65535. nullopt, with `why` said, for anything else (vfleet-view --listen, vfleet-launch --view).
struct ListenAddress {
  std::string host;
  int port = 0;
};
std::optional<ListenAddress> ParseListenAddress(const std::string& text, std::string& why);

}  // namespace vfleet::service
