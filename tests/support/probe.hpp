#pragma once
// A participant that listens to what a fleet publishes: the latest status, state and command of
// each boat, every event. For service tests on the in-process bus (in_process_fleet.hpp).

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/msgs/messages.hpp"
#include "common/transport/bus.hpp"

namespace vfleet::test {

class Probe {
 public:
  explicit Probe(transport::Bus& bus)
      : status_in_(transport::MakeReader(bus, transport::InPartition(transport::kBoatStatusTopic, transport::kAnyPartition))),
        events_in_(transport::MakeReader(bus, transport::InPartition(transport::kEventTopic, transport::kAnyPartition))),
        fleet_in_(transport::MakeReader(bus, transport::kFleetStateTopic)),
        bus_(bus) {}

  // Takes everything that arrived.
  void Take() {
    for (auto& s : status_in_->Take()) {
      const std::string id = s.vehicle_id;
      statuses_[id] = std::move(s);
    }
    for (auto& e : events_in_->Take()) events_.push_back(std::move(e));
    for (auto& f : fleet_in_->Take()) {
      for (auto& s : f.states) {
        const std::string id = s.vehicle_id;
        states_[id] = s;
        // Each boat's commands come in its own partition: listen there once the boat is known
        // (transient local: its recent commands come too).
        if (commands_in_.count(id) == 0) {
          commands_in_[id] = transport::MakeReader(bus_, transport::CommandTopicOf(states_.find(id)->first));
        }
      }
      fleets_.push_back(std::move(f));
    }
    for (auto& [boat, reader] : commands_in_) {
      for (auto& c : reader->Take()) {
        const std::string id = c.vehicle_id;
        commands_[id] = std::move(c);
      }
    }
  }

  const msgs::BoatStatus& status(const std::string& id) const { return At(statuses_, id, "status"); }
  const msgs::VehicleState& state(const std::string& id) const { return At(states_, id, "state"); }
  const msgs::ActuatorCommand& last_command(const std::string& id) const { return At(commands_, id, "command"); }
  const std::vector<msgs::Event>& events() const { return events_; }
  const std::vector<msgs::FleetState>& fleet_states() const { return fleets_; }

  int Count(msgs::EventKind kind, const std::string& subject) const {
    int n = 0;
    for (const auto& e : events_) n += e.kind == kind && e.subject == subject ? 1 : 0;
    return n;
  }
  const msgs::Event* FirstEvent(msgs::EventKind kind, const std::string& subject, const std::string& other) const {
    for (const auto& e : events_) {
      if (e.kind == kind && e.subject == subject && e.other == other) return &e;
    }
    return nullptr;
  }
  bool Entered(const std::string& boat, const std::string& phase) const {
    return FirstEvent(msgs::EventKind::kPhaseChange, boat, phase) != nullptr;
  }

 private:
  template <typename T>
  static const T& At(const std::map<std::string, T>& m, const std::string& id, const char* what) {
    auto it = m.find(id);
    if (it == m.end()) throw std::out_of_range(std::string("probe: no ") + what + " of '" + id + "' heard");
    return it->second;
  }

  std::unique_ptr<transport::Reader<msgs::BoatStatus>> status_in_;
  std::unique_ptr<transport::Reader<msgs::Event>> events_in_;
  std::unique_ptr<transport::Reader<msgs::FleetState>> fleet_in_;
  transport::Bus& bus_;
  std::map<std::string, std::unique_ptr<transport::Reader<msgs::ActuatorCommand>>> commands_in_;
  std::map<std::string, msgs::BoatStatus> statuses_;
  std::map<std::string, msgs::VehicleState> states_;
  std::map<std::string, msgs::ActuatorCommand> commands_;
  std::vector<msgs::Event> events_;
  std::vector<msgs::FleetState> fleets_;
};

}  // namespace vfleet::test
