#pragma once
// vfleet-physics' logic: the sea. Integrates every boat's model from its actuator commands, the
// wind and the current; publishes the clock, the wind and the states; detects collisions
// (boat-boat and boat-contact, with sizes) and publishes them as events.
//
// Lock-step protocol, one control period per step k:
//   Clock(k) -> [ContactList(k) from every broadcaster] -> Wind (1 Hz), FleetState(k) (and each
//   VehicleState(k) on the keyed topic)
//   -> ActuatorCommand(k) from every boat that is up -> integrate one period -> k + 1.
// A wait that runs past step_timeout_s is reported and the step goes on with what is known, so
// a dead process slows a run down but never hangs it. Real-time and scaled modes pace the
// same steps by the wall clock and never wait for answers.
//
// Faults: a boat's controller silent for the scenario's watchdog_s (wall time) leaves its hull
// unattended (motor stopped, sheet eased) until it answers again, and says so in an event; in
// lock-step it is not waited for meanwhile, so a boat dead for good costs the run one watchdog
// period, not a step timeout at every step. A
// physics started while a run is under way (the boats' commands, transient local, tell it: each
// echoes the state it answers) takes the run up at the newest step every boat has answered,
// from those states, instead of starting it again.

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/core/clock.hpp"
#include "common/msgs/contact_lists_by_step.hpp"
#include "common/msgs/messages.hpp"
#include "common/scenario/scenario.hpp"
#include "common/transport/bus.hpp"
#include "common/transport/partition_readers.hpp"
#include "common/vehicle/vessel.hpp"
#include "common/vehicle/wind.hpp"
#include "services/common/heartbeat.hpp"

namespace vfleet::physics {

struct PhysicsOptions {
  double start_timeout_s = 30;   // how long to wait for the boats (and their mission acks)
  bool expect_contacts = false;  // a broadcaster runs: wait for its ContactList every step
  std::optional<double> duration_s;  // overrides the scenario's
  int expect_readers = 0;  // wait until the states have this many readers (boats, broadcaster, recorder)
};

struct RunStats {
  std::uint64_t steps = 0;
  // Lock-step: steps that waited past the timeout. Real time: steps integrated more than a
  // period after they were due (the machine fell behind).
  std::uint64_t late_steps = 0;
  // Real time and scaled: answers that came after their step had been integrated on an older
  // command (the boats do not keep up with the clock).
  std::uint64_t late_answers = 0;
  std::optional<std::uint64_t> taken_up_at;  // the step a restarted physics went on from
  std::uint64_t foreign_commands = 0;        // commands for another boat in a boat's partition: dropped
  std::uint64_t foreign_statuses = 0;        // statuses alike
  double wall_s = 0;
  std::uint64_t collisions = 0;
};

class PhysicsNode {
 public:
  // `clock` paces real-time runs and times the waits (a test may pass a ManualClock).
  PhysicsNode(scenario::Scenario scenario, PhysicsOptions options, transport::Bus& bus, Clock& clock = SystemClock());

  // Makes all the progress it can without waiting: takes what arrived, moves the run on as far
  // as the protocol allows. True if anything moved.
  bool Poll();
  // Poll, then wait for data (at most max_wait, and no longer than the next deadline: a step's
  // timeout, a real-time step's due time), then Poll again. False once the run is finished.
  bool Spin(std::chrono::nanoseconds max_wait);
  // Ends the run now if it has not ended: the clock says finished, the last samples are
  // acknowledged (up to 5 s each, or briefly when `hurry`: a stop on a signal). Idempotent.
  void Finish(bool hurry = false);

  // Runs the whole scenario, or until stop() turns true. Returns the statistics.
  template <typename StopFn>
  RunStats Run(StopFn stop) {
    while (!stop() && Spin(std::chrono::milliseconds(50))) {
    }
    Finish(stop());
    return stats();
  }

  bool finished() const noexcept { return stage_ == Stage::kFinished; }
  std::uint64_t step() const noexcept { return step_; }
  RunStats stats() const;
  const std::string& who() const noexcept { return who_; }

 private:
  // Where the lock-step protocol of the current step stands (see the top of this file).
  enum class Stage { kWaitingForFleet, kAwaitingContacts, kAwaitingCommands, kFinished };

  struct Boat {
    scenario::BoatConfig config;
    std::unique_ptr<vehicle::Hull> hull;
    msgs::ActuatorCommand command;  // the last one received
    bool up = false;                // up at the start or has answered: watched, and waited for in lock-step
    Eigen::Vector2d last_position = Eigen::Vector2d::Zero();
    Clock::TimePoint heard{};       // its last command, or the state it owes an answer to
    bool unattended = false;        // the watchdog took over
    bool sent_state = false;        // a fleet state has named it
    bool warned_intent = false;     // a non-finite intent was logged
    std::uint64_t late_answers = 0;  // out of lock-step: answers that came after their step
  };

  bool PollFleet();
  // A run under way (commands that answer steps): go on from the newest step all boats have
  // answered. False if there is none.
  bool TakeUp();
  void Watchdog();
  // When the watchdog would next take a hull over (none: no boat it watches).
  std::optional<Clock::TimePoint> NextWatchdogDue() const;
  // A boat whose answer the lock-step waits for: up, and not taken over by the watchdog.
  static bool Awaited(const Boat& b) { return b.up && !b.unattended; }
  // One of physics' events: from the source physics, stamped with the current step.
  void PublishEvent(msgs::EventKind kind, const std::string& subject, const std::string& other,
                    const std::string& detail, const Eigen::Vector2d& at = Eigen::Vector2d::Zero());
  void ReportWatchdog(const std::string& boat, const std::string& what, const std::string& detail);
  bool PollContacts();
  bool PollCommands();
  // Out of lock-step: counts an answer that came after its step, and reports a boat's first.
  void ReportLateAnswer(Boat& b, std::uint64_t answered);
  std::string LateAnswersText() const;  // for the last log line ("" if every answer came in time)
  // Whether every reader of the fleet states has the run's first (waited for at most
  // kFirstStatesAckWait, a slice at a time); see PollCommands.
  bool FirstStatesAcknowledged();
  void BeginStep();
  // True once the current stage's deadline has passed; counts the step as late and says why.
  bool TimedOut(const char* what);
  bool FleetReady();
  void TakeStatuses();
  void TakeContacts();
  void TakeCommands();
  void ReportStart();
  void PublishStates();
  void DetectCollisions();
  void Integrate();
  msgs::VehicleState StateOf(const Boat& boat) const;
  bool lock_step() const noexcept { return scenario_.clock.mode == msgs::ClockMode::kLockStep; }
  Clock::TimePoint DueTime() const;  // real-time and scaled runs: when the current step ends

  scenario::Scenario scenario_;
  PhysicsOptions options_;
  std::string who_ = "vfleet-physics";
  transport::Bus& bus_;
  Clock& clock_;
  std::unique_ptr<transport::Writer<msgs::SimClock>> clock_out_;
  std::unique_ptr<transport::Writer<msgs::SimClock>> run_out_;
  std::unique_ptr<transport::Writer<msgs::FleetState>> fleet_out_;
  std::unique_ptr<transport::Writer<msgs::Wind>> wind_out_;
  std::unique_ptr<transport::Writer<msgs::VehicleState>> state_out_;
  std::unique_ptr<transport::Writer<msgs::Event>> event_out_;
  service::HeartbeatSender heartbeat_;
  // One per boat, in that boat's partition (transport::CommandTopicOf): only boat-ID may write
  // there on a secure fleet, and a command there naming another boat is dropped and counted.
  transport::PartitionReaders<msgs::ActuatorCommand> commands_in_;
  // Every boat's new commands, boat by boat.
  std::vector<msgs::ActuatorCommand> TakeCommandSamples();
  std::unique_ptr<transport::Reader<msgs::ContactList>> contacts_in_;
  // One per boat, in its partition (transport::StatusTopicOf): a boat cannot ack for another.
  transport::PartitionReaders<msgs::BoatStatus> status_in_;

  std::vector<Boat> boats_;
  vehicle::WindModel wind_;
  msgs::ContactListsByStep contacts_;
  bool contacts_waited_out_ = false;  // a step timed out with no contact list heard at all
  std::map<std::string, std::uint32_t> acked_revision_;
  std::map<std::string, std::uint64_t> status_stamp_;  // a boat that has answered a step says so
  std::map<std::string, std::map<std::uint64_t, msgs::ActuatorCommand>> early_commands_;  // before the start
  std::set<std::pair<std::string, std::string>> touching_;  // pairs in contact now
  bool warned_sources_ = false;  // more contact sources than a fleet state names
  bool has_wind_ = false;
  std::optional<Clock::TimePoint> first_states_until_;  // the run's first states are out; acks awaited until then
  bool first_states_acked_ = false;
  std::uint64_t wind_stamp_ns_ = 0;  // of the newest wind measurement published
  Stage stage_ = Stage::kWaitingForFleet;
  Clock::TimePoint deadline_;   // of the current stage
  Clock::TimePoint run_start_;  // the first step's start
  std::uint64_t step_ = 0;
  std::uint64_t last_step_ = 0;
  std::uint64_t period_ns_ = 0;
  RunStats stats_;
};

}  // namespace vfleet::physics
