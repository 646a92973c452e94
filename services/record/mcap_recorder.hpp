#pragma once
// vfleet-record's loop: raw readers on every topic (or those asked for), each sample written to
// an MCAP file as it came off the wire: one channel per topic, one omgidl schema per IDL type.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/core/result.hpp"
#include "common/record/mcap_writer.hpp"
#include "common/transport/raw_bus.hpp"

namespace vfleet::record {

class McapRecorder {
 public:
  // `topics`: names of topics.hpp to record (empty: all). Unknown names are an error.
  static Result<std::unique_ptr<McapRecorder>> Create(transport::RawBus& bus, McapWriter& out,
                                                      const std::vector<std::string>& topics);

  // Writes every sample received since the last call; returns how many.
  Result<std::size_t> Pump();

  // Writers matched on `topic` (0 if it is not recorded).
  int matched_writers(const std::string& topic) const;
  std::uint64_t dropped() const;
  // "vf_fleet_state 3, vf_actuator_command 5": the samples each topic's reader was told it lost
  // ("" none).
  std::string Losses() const;

 private:
  struct Channel {
    std::string topic;
    std::uint16_t id;
    std::unique_ptr<transport::RawReader> reader;
  };
  McapRecorder(McapWriter& out) : out_(out) {}
  McapWriter& out_;
  std::vector<Channel> channels_;
};

}  // namespace vfleet::record
