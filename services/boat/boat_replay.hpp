#pragma once
// vfleet-boat --replay: one boat's controller re-run offline against the inputs a recording holds
// (fleet states, wind, contacts, missions, fleet commands, heartbeats, the run's end), in the
// order they were heard, on the in-process bus with a clock that follows the recording's receive
// times. Its commands are compared with the ones the boat sent in the recorded run: identical for
// a lock-step recording of the same code and tuning; otherwise the first step that differs, by
// how much, and how many do. The regression test for a guidance change.

#include <ostream>
#include <cstdint>
#include <string>
#include <vector>

#include "services/boat/boat_node.hpp"

namespace vfleet::boat {

struct RecordedSample {
  std::string topic;
  std::uint64_t log_time_ns;
  std::vector<std::uint8_t> cdr;
};

// What a boat reads from a recording, in file order, and the boats' recorded commands apart; read
// once for both calls below.
struct RecordedRun {
  std::string file;
  std::vector<RecordedSample> inputs;
  std::vector<RecordedSample> commands;
  std::string truncated;  // how the file ends early ("" when it does not)
  std::string other_contract;  // transport::OtherWireContract of its first schema that is not ours
};
Result<RecordedRun> ReadRecordedRun(const std::string& file);

// Exit status: 0 identical, 1 differences, 2 the recording cannot be replayed (no such boat, a
// message that does not decode).
int ReplayBoat(const RecordedRun& run, const BoatConfig& config, std::ostream& out);

// The kind of boat `id` as the recording's first fleet state holding it says; an error if it
// holds no state of that boat.
Result<vehicle::VesselKind> RecordedKind(const RecordedRun& run, const std::string& id);

// The contact range the run cut boat `id`'s own lists to (scenario ais.range_m), 0 if it sent the
// boat none; an error if such a list does not decode or names no usable range.
Result<double> RecordedContactRange(const RecordedRun& run, const std::string& id);

}  // namespace vfleet::boat
