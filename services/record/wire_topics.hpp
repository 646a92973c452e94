#pragma once
// Every topic of topics.hpp as a recorder and a replayer handle it: by name, as CDR bytes, with
// its IDL type, raw endpoints on a RawBus, and a decoder of its bytes into CSV rows.

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "common/core/result.hpp"
#include "common/transport/raw_bus.hpp"

namespace vfleet::record {

// Samples per instance a replayer's writer keeps (and so the most it sends before waiting for
// every reader to acknowledge, in lock-step).
inline constexpr int kReplayHistory = 512;

struct WireTopic {
  std::string name;  // "vf_vehicle_state"
  std::string type;  // "vfleet::wire::VehicleState"
  // A reader of every partition the topic uses (commands: every boat's).
  std::function<std::unique_ptr<transport::RawReader>(transport::RawBus&)> open_reader;
  // A writer for a sample's bytes: in the partition the sample's key names where the topic is
  // partitioned by key (the partition is read from the bytes, which are checked on the way).
  std::function<Result<std::unique_ptr<transport::RawWriter>>(transport::RawBus&, const std::vector<std::uint8_t>&)> open_writer;
  // The partition a sample belongs in ("" the default; an error if the bytes do not decode).
  std::function<Result<std::string>(const std::vector<std::uint8_t>&)> partition_of;
  // CSV: the header line, and the rows of one sample (several for lists: one per state, contact).
  std::string csv_header;
  std::function<Result<bool>(const std::vector<std::uint8_t>&, std::ostream&)> csv_rows;
};

const std::vector<WireTopic>& WireTopics();
const WireTopic* FindWireTopic(std::string_view name);

}  // namespace vfleet::record
