#pragma once
// vfleet-shore's logic: the shore-station commander. Pushes missions (numbering revisions above
// whatever the boat already has) and waits for the acknowledgements, sends fleet commands, and
// keeps a picture of the fleet from the boats' statuses.

#include <chrono>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "common/msgs/messages.hpp"
#include "common/transport/bus.hpp"

namespace vfleet::shore {

struct Seen {
  msgs::BoatStatus status;
  std::chrono::steady_clock::time_point at;
};

class ShoreStation {
 public:
  explicit ShoreStation(transport::Bus& bus);

  // Publishes each mission with a fresh revision; returns the revisions sent, by vehicle.
  std::map<std::string, std::uint32_t> Push(std::vector<msgs::Mission> missions,
                                            std::chrono::milliseconds learn_for);
  // Waits until every boat acknowledged (or rejected) its revision; returns the boats that did
  // neither in time.
  std::vector<std::string> AwaitAcks(const std::map<std::string, std::uint32_t>& sent,
                                     std::chrono::milliseconds timeout, std::ostream& out);

  void Command(const std::string& target, msgs::FleetCommandKind kind, const std::string& argument);

  // Takes new statuses; prints changes of phase, mode or revision when `out` is given.
  void Update(std::ostream* out);
  bool Spin(std::chrono::milliseconds max_wait, std::ostream* out);  // false once the run finished
  void PrintTable(std::ostream& out) const;
  const std::map<std::string, Seen>& fleet() const noexcept { return fleet_; }
  std::size_t connected_writers() const;
  // Readers of the (volatile) fleet commands: a command sent before a boat's reader has matched
  // is lost to it, so senders wait for these to cover the fleet.
  std::size_t command_readers() const;

 private:
  transport::Bus& bus_;
  std::unique_ptr<transport::Writer<msgs::Mission>> missions_out_;
  std::unique_ptr<transport::Writer<msgs::FleetCommand>> commands_out_;
  std::unique_ptr<transport::Reader<msgs::BoatStatus>> status_in_;
  std::unique_ptr<transport::Reader<msgs::SimClock>> clock_in_;
  std::map<std::string, Seen> fleet_;
  std::uint32_t command_sequence_ = 0;
  bool finished_ = false;
};

}  // namespace vfleet::shore
