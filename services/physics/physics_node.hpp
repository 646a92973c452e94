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

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "common/msgs/contact_lists_by_step.hpp"
#include "common/msgs/messages.hpp"
#include "common/scenario/scenario.hpp"
#include "common/transport/bus.hpp"
#include "common/vehicle/motorboat_model.hpp"
#include "common/vehicle/sailboat_model.hpp"
#include "common/vehicle/wind.hpp"

namespace vfleet::physics {

struct PhysicsOptions {
  double start_timeout_s = 30;   // how long to wait for the boats (and their mission acks)
  bool expect_contacts = false;  // a broadcaster runs: wait for its ContactList every step
  std::optional<double> duration_s;  // overrides the scenario's
  int expect_readers = 0;  // wait until the states have this many readers (boats, broadcaster, recorder)
};

struct RunStats {
  std::uint64_t steps = 0;
  std::uint64_t late_steps = 0;  // steps that waited past the timeout
  double wall_s = 0;
  std::uint64_t collisions = 0;
};

class PhysicsNode {
 public:
  PhysicsNode(scenario::Scenario scenario, PhysicsOptions options, transport::Bus& bus);

  // Runs the whole scenario (or until stop() turns true). Returns the statistics.
  template <typename StopFn>
  RunStats Run(StopFn stop) {
    WaitForFleet(stop);
    const auto start = std::chrono::steady_clock::now();
    while (step_ <= last_step_ && !stop()) DoStep(start);
    Finish();
    stats_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats_;
  }

  const std::string& who() const noexcept { return who_; }

 private:
  struct Boat {
    scenario::BoatConfig config;
    std::variant<vehicle::SailboatModel, vehicle::MotorboatModel> model;
    msgs::ActuatorCommand command;  // the last one received
    bool up = false;                // has answered at least once: waited for in lock-step
    Eigen::Vector2d last_position = Eigen::Vector2d::Zero();
  };

  template <typename StopFn>
  void WaitForFleet(StopFn stop) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.start_timeout_s);
    while (!FleetReady() && !stop() && std::chrono::steady_clock::now() < deadline) {
      bus_.Wait(std::chrono::milliseconds(50));
      TakeStatuses();
    }
    ReportStart();
  }

  bool FleetReady();
  void TakeStatuses();
  void ReportStart();
  void DoStep(std::chrono::steady_clock::time_point start);
  bool WaitUntil(const std::function<bool()>& done, const std::string& what);
  void PublishStates();
  void DetectCollisions();
  void Integrate();
  void Finish();
  msgs::VehicleState StateOf(const Boat& boat) const;

  scenario::Scenario scenario_;
  PhysicsOptions options_;
  std::string who_ = "vfleet-physics";
  transport::Bus& bus_;
  std::unique_ptr<transport::Writer<msgs::SimClock>> clock_out_;
  std::unique_ptr<transport::Writer<msgs::SimClock>> run_out_;
  std::unique_ptr<transport::Writer<msgs::FleetState>> fleet_out_;
  std::unique_ptr<transport::Writer<msgs::Wind>> wind_out_;
  std::unique_ptr<transport::Writer<msgs::VehicleState>> state_out_;
  std::unique_ptr<transport::Writer<msgs::Event>> event_out_;
  std::unique_ptr<transport::Reader<msgs::ActuatorCommand>> commands_in_;
  std::unique_ptr<transport::Reader<msgs::ContactList>> contacts_in_;
  std::unique_ptr<transport::Reader<msgs::BoatStatus>> status_in_;

  std::vector<Boat> boats_;
  vehicle::WindModel wind_;
  msgs::ContactListsByStep contacts_;
  std::map<std::string, std::uint32_t> acked_revision_;
  std::set<std::pair<std::string, std::string>> touching_;  // pairs in contact now
  std::uint64_t step_ = 0;
  std::uint64_t last_step_ = 0;
  std::uint64_t period_ns_ = 0;
  RunStats stats_;
};

}  // namespace vfleet::physics
