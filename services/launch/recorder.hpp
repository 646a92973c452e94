#pragma once
// The launcher's recorder: a participant that reads what a run publishes (the fleet's states,
// the contact lists, the events, the boats' statuses, the run's end) into a Record
// (record.hpp), from which the run folder is written (report.hpp).

#include <chrono>
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "common/transport/bus.hpp"
#include "common/transport/partition_readers.hpp"
#include "services/launch/record.hpp"

namespace vfleet::launch {

class Recorder {
 public:
  // `boats`: the run's, whose statuses are each read in the boat's partition (partition_readers.hpp).
  Recorder(transport::Bus& bus, const std::vector<std::string>& boats);

  // Adds what arrived to `r`; collisions and refused missions are also written to `log`.
  void Take(Record& r, std::ostream* log);
  bool Wait(std::chrono::nanoseconds t) { return bus_.Wait(t); }
  // Events are recorded only for known subjects (the scenario's boats and obstacles), once any is
  // known: a stray process on the same domain must not put events in the record.
  void Know(const std::string& id) { known_.insert(id); }
  // The boats' event and status writers it has matched (each boat has one of each).
  int matched_boats() const { return std::min(boat_events_.matched_writers(), status_.matched_writers()); }
  // Samples dropped for naming another writer than their partition's: a fault or a forgery.
  std::uint64_t foreign_samples() const noexcept {
    return status_.foreign() + boat_events_.foreign() + physics_events_.foreign();
  }
  int matched_broadcasters() const { return contacts_->matched_writers(); }

 private:
  transport::Bus& bus_;
  std::unique_ptr<transport::Reader<msgs::FleetState>> states_;
  std::unique_ptr<transport::Reader<msgs::ContactList>> contacts_;
  // Events, each writer's in its partition (topics.hpp, EventTopicOf).
  transport::PartitionReaders<msgs::Event> boat_events_;
  transport::PartitionReaders<msgs::Event> physics_events_;
  transport::PartitionReaders<msgs::BoatStatus> status_;
  std::unique_ptr<transport::Reader<msgs::SimClock>> clock_;
  std::set<std::string> known_;
};

}  // namespace vfleet::launch
