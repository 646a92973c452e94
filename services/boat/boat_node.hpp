#pragma once
// vfleet-boat's logic: the paper's four-step loop for one boat, over the bus.
//   1. sensors: its VehicleState (and the fleet's), the wind, the contacts;
//   2. high-level control: the mission's phases and transitions (common/mission), fleet commands,
//      failsafes (failsafe_monitor.hpp);
//   3. the field at the boat's position, with live data bound (contacts, measured wind);
//   4. low-level control: rudder and sheet, or thrust and steering (common/vehicle/vessel.hpp).
// It answers every state with one ActuatorCommand for the same step (echoing the state, so that a
// restarted physics can go on from it), so lock-step runs are deterministic, and reports a
// BoatStatus (which doubles as the mission acknowledgement and says where the boat stands in
// its mission). A mission that fails validation is refused with the reason on the status; the
// last good mission keeps running. A restarted boat resumes where its status last said it was
// (the shore keeps that on the mission's sample). A second process claiming a boat's id is
// refused: for its first claim_window a process reads the boats' statuses; one that finds the
// id held (id_claimed) by another refuses (exit 2), and says so on the bus.

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/core/clock.hpp"
#include "common/field/field.hpp"
#include "common/mission/controller.hpp"
#include "common/mission/dead_end.hpp"
#include "common/msgs/contact_lists_by_step.hpp"
#include "common/msgs/messages.hpp"
#include "common/transport/bus.hpp"
#include "common/transport/partition_readers.hpp"
#include "common/vehicle/vessel.hpp"
#include "services/boat/contact_picture.hpp"
#include "services/boat/failsafe_monitor.hpp"

namespace vfleet::boat {

struct BoatConfig {
  std::string id;
  vehicle::VesselKind kind = vehicle::VesselKind::kMotorboat;
  // Wait up to this long (wall time, on the node's clock) for the step's contact lists (the
  // fleet's, from physics, and every broadcaster's) before answering with what is known.
  // Lock-step runs rely on it.
  std::chrono::milliseconds wait_for_step{2000};
  double status_period_s = 1.0;   // status at least this often (simulated time)
  double home_attraction_k = 30;  // return-home field: a long-range point at home, enlarged
  // Home (local frame): where "return home" leads. Unset, the first position the process hears,
  // which for a restarted process is not where the boat started: the launcher passes the start.
  std::optional<Eigen::Vector2d> home;
  // How long a new process listens for another one already running under its id before it
  // holds the id (statuses are transient local: they come right after discovery, which takes up
  // to a few seconds for a participant that replaces a killed one). It answers meanwhile: a
  // restarted boat must not stall the run.
  std::chrono::milliseconds claim_window{3000};
  ContactPolicy contacts;  // how reports are carried on and when they are too old
  std::uint64_t instance = 0;  // 0: drawn at random
  // The hull's models and controller parameters (--controller tuning); unset: the kind's defaults.
  std::optional<vehicle::BoatSetup> setup;
  // Tell the other boats the velocity it steers for (its commands' intent, passed on by physics):
  // their predictive fields and `cpa` conditions follow it. Off: they predict it along its velocity.
  bool share_intent = true;
};

class BoatNode {
 public:
  // `clock` times the waits for a step's inputs and the failsafes (a test may pass a ManualClock).
  BoatNode(BoatConfig config, transport::Bus& bus, Clock& clock = SystemClock());

  // Takes what arrived, acts on it, waits at most max_wait for more. False once the clock
  // says the run is finished, or once the boat has refused to run (refusal()).
  bool Spin(std::chrono::nanoseconds max_wait);

  std::uint32_t active_revision() const noexcept { return mission_ ? active_revision_ : 0; }
  const std::string& who() const noexcept { return who_; }
  // What the boat reports (its last BoatStatus as built, published or about to be).
  const msgs::BoatStatus& status() const noexcept { return status_; }
  // Why this process gave up its id ("" while it runs): another one claims it.
  const std::string& refusal() const noexcept { return refusal_; }
  const FailsafeMonitor& failsafes() const noexcept { return monitor_; }
  // What this boat wrote (commands, status, events), for service::AwaitLastAcknowledgments before it ends.
  std::vector<transport::WriterBase*> writers() const {
    return {command_out_.get(), status_out_.get(), events_out_.get()};
  }

 private:
  void Receive();
  void OnMission(const msgs::Mission& mission);
  void OnCommand(const msgs::FleetCommand& command);
  void OnStatus(const msgs::BoatStatus& status);
  void WatchDeadEnds(const msgs::VehicleState& s, const mission::Situation& situation, const field::EvalContext& ctx,
                     const field::Vec2& v, bool steering);
  bool StepReady() const;
  void Answer();
  // The failsafes at the boat's time stamp_ns (of the state in hand, or the last one answered).
  void CheckFailsafes(std::uint64_t stamp_ns);
  std::uint64_t LastStamp() const noexcept;
  void ApplyFailsafes(const mission::Situation& situation, mission::Decision& d, bool& halted);
  void PublishStatus(std::uint64_t stamp_ns);
  void PublishEvent(msgs::EventKind kind, std::uint64_t stamp_ns, const std::string& other,
                    const std::string& detail, double x, double y);

  BoatConfig config_;
  std::string who_;
  transport::Bus& bus_;
  Clock& clock_;
  Clock::TimePoint started_at_;
  std::unique_ptr<transport::Reader<msgs::FleetState>> fleet_in_;
  std::unique_ptr<transport::Reader<msgs::Wind>> wind_in_;
  transport::PartitionReaders<msgs::ContactList> contacts_in_;
  bool inputs_wake_ = true;  // contacts_in_ and wind_in_ wake Wait() (only while a state is pending)
  std::unique_ptr<transport::Reader<msgs::Mission>> missions_in_;
  std::unique_ptr<transport::Reader<msgs::FleetCommand>> commands_in_;
  std::unique_ptr<transport::Reader<msgs::SimClock>> run_in_;
  std::unique_ptr<transport::Reader<msgs::Heartbeat>> heartbeat_in_;          // the shore's
  std::unique_ptr<transport::Reader<msgs::Heartbeat>> physics_heartbeat_in_;  // physics'
  std::unique_ptr<transport::Reader<msgs::BoatStatus>> status_in_;
  std::unique_ptr<transport::Writer<msgs::ActuatorCommand>> command_out_;
  std::unique_ptr<transport::Writer<msgs::BoatStatus>> status_out_;
  std::unique_ptr<transport::Writer<msgs::Event>> events_out_;

  // Sensors.
  std::optional<msgs::VehicleState> pending_;  // own state awaiting an answer
  msgs::FleetState pending_fleet_;             // the fleet at that step
  Clock::TimePoint pending_since_;
  std::optional<msgs::ActuatorCommand> last_answer_;  // a step asked again is answered alike
  std::optional<msgs::Wind> wind_;
  msgs::ContactListsByStep contact_lists_;
  bool finished_ = false;
  bool lock_step_ = true;
  std::optional<Eigen::Vector2d> home_;
  std::optional<field::Field> home_field_;  // built once the start (home) is known
  std::optional<Clock::TimePoint> heartbeat_heard_;
  std::optional<Clock::TimePoint> state_heard_;

  // High- and low-level control.
  std::optional<mission::MissionController> mission_;
  std::uint32_t active_revision_ = 0;
  // Operator commands not yet seen by the mission (kept while the boat is stopped or homing).
  static constexpr std::size_t kKeptOperatorCommands = 32;
  std::vector<std::string> operator_commands_;
  // The fleet commands applied lately: the shore resends a command until this boat's status
  // acknowledges it, and a resent one must not act twice (an operator command, say).
  std::vector<std::uint64_t> recent_commands_;
  msgs::BoatMode mode_ = msgs::BoatMode::kIdle;      // as commanded
  msgs::BoatMode reported_mode_ = msgs::BoatMode::kIdle;  // as reported (a mission may stop the motor)
  std::unique_ptr<vehicle::Helm> helm_;
  FailsafeMonitor monitor_;
  mission::DeadEndDetector dead_ends_;
  bool failsafe_phase_ = false;  // the mission runs a failsafe's phase
  bool failsafe_resume_ = true;  // and goes back to the interrupted phase when it ends

  // Reporting.
  msgs::BoatStatus status_;
  bool status_dirty_ = true;
  std::optional<std::string> overflow_logged_phase_;  // the phase whose field was last logged not finite
  std::uint64_t last_status_ns_ = 0;
  bool warned_late_ = false;
  std::size_t reported_too_old_ = 0;  // contact reports left out for their age, as last logged
  std::string refusal_;
  std::map<std::uint64_t, bool> rivals_reported_;  // other instances claiming this id
};

}  // namespace vfleet::boat
