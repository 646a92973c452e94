#pragma once
// vfleet-replay's logic: a recording's messages written again on a DDS domain, in their order,
// paced by their receive times (scaled) or, lock-step, each delivered before the next is sent.

#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "common/core/result.hpp"
#include "common/record/mcap_format.hpp"
#include "common/transport/raw_bus.hpp"

namespace vfleet::record {

struct RepublishOptions {
  double speed = 1.0;      // receive-time seconds per wall second (ignored in lock-step)
  bool lockstep = false;   // no pacing; every reliable reader has each sample before a writer's history could drop it
  std::vector<std::string> topics;  // empty: every topic of the recording
  double wait_for_readers_s = 5;    // before the first message, for every topic to have a reader
  double progress_every_s = 5;
};

struct RepublishReport {
  std::uint64_t sent = 0, refused = 0;
};

// The recording's messages of the chosen topics, in file order (the loading is separate so that
// a bad file is refused before any participant is made).
struct Recording {
  std::vector<std::string> topics;  // by channel id - 1 ("" for a channel of no known topic)
  std::vector<McapMessage> messages;
  std::string truncated;
  std::string other_contract;  // transport::OtherWireContract of its first schema that is not ours
};
Result<Recording> LoadRecording(const std::string& path, const std::vector<std::string>& topics);

Result<RepublishReport> Republish(const Recording& recording, transport::RawBus& bus, const RepublishOptions& options,
                                  std::ostream& log);

}  // namespace vfleet::record
