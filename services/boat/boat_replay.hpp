#pragma once
// vfleet-boat --replay: one boat's controller re-run offline against the inputs a recording holds
// (fleet states, wind, contacts, missions, fleet commands, heartbeats, the run's end), in the
// order they were heard, on the in-process bus with a clock that follows the recording's receive
// times. Its commands are compared with the ones the boat sent in the recorded run: identical for
// a lock-step recording of the same code and tuning; otherwise the first step that differs, by
// how much, and how many do. The regression test for a guidance change.

#include <ostream>
#include <string>

#include "services/boat/boat_node.hpp"

namespace vfleet::boat {

// Exit status: 0 identical, 1 differences, 2 the recording cannot be replayed (unreadable, no
// such boat, a message that does not decode).
int ReplayBoat(const std::string& file, const BoatConfig& config, std::ostream& out);

// The kind of boat `id` as the recording's first fleet state holding it says; an error if the
// file cannot be read or holds no state of that boat.
Result<vehicle::VesselKind> RecordedKind(const std::string& file, const std::string& id);

}  // namespace vfleet::boat
