// vfleet-replay: publishes a recording (vfleet-record's MCAP) again on a DDS domain, so that any
// service can be run against recorded traffic.
#include <CLI/CLI.hpp>

#include <iostream>

#include "common/scenario/scenario.hpp"
#include "common/transport/domain_claim.hpp"
#include "services/common/service_support.hpp"
#include "services/record/republisher.hpp"
#include "services/common/command_line.hpp"

int main(int argc, char** argv) {
  using namespace vfleet;
  CLI::App app{
      "vfleet-replay: publish a recording (run.mcap) again on a DDS domain, in its order, for services to run "
      "against. Paced by the recording's receive times (--speed), or --lockstep: as fast as every reader "
      "acknowledges what it is sent."};
  std::string file;
  record::RepublishOptions o;
  service::DdsOptions dds;
  app.add_option("file", file, "An MCAP file written by vfleet-record")->required();
  app.add_option("--speed", o.speed, "Recording seconds per wall second (default 1)")->check(service::FiniteIn(scenario::kSlowestClock, scenario::kFastestClock));
  app.add_flag("--lockstep", o.lockstep, "No pacing, as fast as every reliable reader acknowledges (none of them misses a sample)");
  app.add_option("--topics", o.topics, "Only these topics (default: all the recording holds)")->delimiter(',');
  app.add_option("--wait-for-readers", o.wait_for_readers_s, "Seconds to wait for every topic to have a reader before sending (default 5)")
      ->check(service::NonNegative());
  app.add_option("--progress-every", o.progress_every_s, "Wall seconds between progress lines (0: none)")
      ->check(service::NonNegative());
  service::AddDdsOptions(app, dds, "DDS domain id to publish on (default 0); not a running fleet's own");
  if (const auto exit_status = vfleet::service::ParseCommandLine(app, argc, argv)) return *exit_status;
  auto recording = record::LoadRecording(file, o.topics);
  if (!recording) {
    std::cerr << "vfleet-replay: " << ToString(recording.errors()) << '\n';
    return 2;
  }
  if (!recording->truncated.empty()) std::cerr << "vfleet-replay: " << file << ": " << recording->truncated << '\n';
  if (!recording->other_contract.empty()) {
    std::cerr << "vfleet-replay: warning: " << file << ": " << recording->other_contract
              << "; readers of this version may refuse its samples\n";
  }
  // Held while it replays: a recording published into a running fleet would be taken for its
  // own traffic (missions, the end of the run), and a launcher must not start on this domain.
  const transport::DomainClaim claim = transport::DomainClaim::Take(dds.domain_id);
  if (claim.outcome() == transport::DomainClaim::Outcome::kHeld) {
    std::cerr << "vfleet-replay: DDS domain " << dds.domain_id
              << " is in use by a vfleet-launch (or another vfleet-replay) on this host: a replay into a running fleet "
                 "would mix the recording into its run; give a domain of its own with --domain\n";
    return 2;
  }
  auto bus = service::MakeRawBus(dds, "replay", "vfleet-replay");
  if (!bus) return 2;
  service::InstallStopHandlers();
  service::Log("vfleet-replay", std::to_string(recording->messages.size()) + " messages of " + file + " to DDS domain " +
                                    std::to_string(dds.domain_id) + " (" + bus->transport_description() + ")");
  try {
    auto report = record::Republish(*recording, *bus, o, std::cerr);
    if (!report) {
      std::cerr << "vfleet-replay: " << ToString(report.errors()) << '\n';
      return 2;
    }
    service::Log("vfleet-replay", std::to_string(report->sent) + " messages sent" +
                                      (report->refused > 0 ? ", " + std::to_string(report->refused) + " refused" : ""));
    return report->refused > 0 ? 1 : 0;
  } catch (const transport::EndpointRefused& e) {
    std::cerr << "vfleet-replay: " << e.what() << '\n';
    return 2;
  }
}
