#pragma once
// vfleet-shore's logic: the shore-station commander. Pushes missions (numbering revisions above
// whatever the boat already has) and follows their acknowledgements, sends fleet commands, and
// keeps a picture of the fleet from the boats' statuses. It sends a heartbeat every second
// (the boats' lost-shore failsafe), and keeps on each mission's transient-local sample where
// its boat stands (the boat's status says), so that a restarted boat resumes there. Restarted
// itself, it takes back the missions the boats still run (Adopt) instead of pushing them anew.
//
// The primitives (Update, Push, Unanswered, Command) never wait; the helpers built on them
// (LearnFleet, AwaitAcks, CommandAcknowledged) wait on the bus up to a deadline of the station's
// clock.

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "common/core/clock.hpp"
#include "common/msgs/messages.hpp"
#include "common/transport/bus.hpp"
#include "common/transport/partition_readers.hpp"
#include "services/common/heartbeat.hpp"

namespace vfleet::shore {

struct Seen {
  msgs::BoatStatus status;
  Clock::TimePoint at;  // when it arrived, on the station's clock
};

// Revisions sent, by vehicle.
using Sent = std::map<std::string, std::uint32_t>;

class ShoreStation {
 public:
  // `boats`: the boats whose statuses it acts on, each read in its own partition, where only that
  // boat may write on a secure fleet (a status there naming another boat is dropped and counted);
  // none: every boat it hears, in any partition (`status`, a command to every boat).
  explicit ShoreStation(transport::Bus& bus, Clock& clock = SystemClock(), const std::vector<std::string>& boats = {});

  // Takes new statuses; prints changes of phase, mode or revision when `out` is given.
  void Update(std::ostream* out);
  // Waits for data (at most max_wait), then Update. False once the run finished.
  bool Spin(std::chrono::milliseconds max_wait, std::ostream* out);

  // Publishes each mission with a revision above anything its boat has accepted or refused (as
  // far as the statuses heard so far tell); returns the revisions sent.
  Sent Push(std::vector<msgs::Mission> missions);
  // Each mission its boat already runs (its status shows a revision and this mission's digest) is
  // taken back as it is: at that revision, where the boat stands; the others are pushed, but to a
  // boat that runs another mission than the one given (pushed by someone else meanwhile): that
  // one is left to it. Returns the pushed ones; `adopted` gets the ids of the boats taken back,
  // `left` those left to what they run.
  Sent Adopt(std::vector<msgs::Mission> missions, std::vector<std::string>* adopted,
             std::vector<std::string>* left = nullptr);
  // From now on, a mission that another writer pushes to one of this station's boats (a one-shot
  // `vfleet-shore push`) is kept by this station once the boat acknowledges it, as its own are:
  // on the wire where the boat stands, so that a restarted boat takes it up rather than the one
  // this station pushed before. False if this participant may not read missions (a keystore
  // issued before shore stations did).
  bool KeepOthersMissions();
  // For a one-shot station (`vfleet-shore push`) before it exits, so that its missions outlive
  // it: waits until its missions' writer has matched no new reader for `quiet` (a run's shore
  // may discover this process only now, and keeps a mission only if it has heard it), at most
  // `limit`, then for every matched reader's acknowledgement.
  void HandOver(std::chrono::milliseconds quiet, std::chrono::milliseconds limit);
  // The boats that have neither acknowledged nor refused what was sent them.
  std::vector<std::string> Unanswered(const Sent& sent) const;
  // What each boat answered: "m1: acknowledged mission 'x' revision 3", "... REJECTED ...", or
  // "no acknowledgement".
  void ReportAnswers(const Sent& sent, std::ostream& out) const;
  // Sends one fleet command (once); returns its sequence number, which the boats that receive
  // it report in their statuses.
  std::uint64_t Command(const std::string& target, msgs::FleetCommandKind kind, const std::string& argument);
  // Sends a fleet command to `target` ("*": every boat heard) and resends it, under the same
  // sequence, until every targeted boat's status reports it or timeout: fleet commands are
  // volatile, and a boat whose reader had not matched this writer yet would miss a single send.
  // Prints each boat's answer; returns the boats that did not acknowledge.
  std::vector<std::string> CommandAcknowledged(const std::string& target, msgs::FleetCommandKind kind,
                                               const std::string& argument, std::chrono::milliseconds timeout,
                                               std::ostream& out);

  // Listens until every boat of `ids` has reported (statuses are transient local: a boat's
  // arrives shortly after discovery), for at most `window`, then a little longer for stragglers.
  // Once a boat heard says a run is under way (a station restarted in it), up to `under_way`:
  // discovery of the others may take seconds, and a boat not heard would be pushed its mission
  // afresh.
  void LearnFleet(const std::vector<std::string>& ids, std::chrono::milliseconds window,
                  std::chrono::milliseconds under_way = std::chrono::milliseconds(0));
  // Waits until every boat answered its revision, the run ended, or timeout; prints the
  // answers; returns the boats that did not answer.
  std::vector<std::string> AwaitAcks(const Sent& sent, std::chrono::milliseconds timeout, std::ostream& out);

  void PrintTable(std::ostream& out) const;
  const std::map<std::string, Seen>& fleet() const noexcept { return fleet_; }
  bool finished() const noexcept { return finished_; }

 private:
  transport::Bus& bus_;
  Clock& clock_;
  std::unique_ptr<transport::Writer<msgs::Mission>> missions_out_;
  std::unique_ptr<transport::Writer<msgs::FleetCommand>> commands_out_;
  service::HeartbeatSender heartbeat_;
  transport::PartitionReaders<msgs::BoatStatus> status_in_;
  std::unique_ptr<transport::Reader<msgs::SimClock>> clock_in_;
  std::unique_ptr<transport::Reader<msgs::Mission>> missions_in_;  // KeepOthersMissions
  msgs::FleetCommand NewCommand(const std::string& target, msgs::FleetCommandKind kind, const std::string& argument);
  bool Send(const msgs::FleetCommand& command);
  // A boat's status moved on in its mission: the kept mission sample says where it now stands.
  void KeepResume(const msgs::BoatStatus& status);
  // Another writer's mission that the boat now acknowledges becomes the one this station keeps.
  void TakeOverAcknowledged(const msgs::BoatStatus& status);

  std::map<std::string, Seen> fleet_;
  std::map<std::string, msgs::Mission> missions_;  // the last one sent to each boat
  std::map<std::string, msgs::Mission> others_;    // the newest another writer sent, not yet acknowledged
  std::uint64_t command_sequence_;  // drawn from the wall clock: unique across shore processes
  bool finished_ = false;
};

}  // namespace vfleet::shore
