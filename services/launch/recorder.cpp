#include "services/launch/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "services/common/service_support.hpp"

namespace vfleet::launch {

Recorder::Recorder(transport::Bus& bus, const std::vector<std::string>& boats)
    : bus_(bus),
      states_(transport::MakeReader(bus, transport::kFleetStateTopic)),
      contacts_(transport::MakeReader(bus, transport::kContactListTopic)),
      boat_events_(bus, transport::kEventTopic, boats, service::LogForeign<msgs::Event>("vfleet-launch", "an event")),
      physics_events_(bus, transport::kEventTopic, {std::string(transport::kPhysicsSource)},
                      service::LogForeign<msgs::Event>("vfleet-launch", "an event")),
      status_(bus, transport::kBoatStatusTopic, boats, service::LogForeign<msgs::BoatStatus>("vfleet-launch", "a status")),
      clock_(transport::MakeReader(bus, transport::kRunStateTopic)) {
  // The run's record is written in batches (the launcher's loop wakes at least every 100 ms):
  // a sample per step each waking the launcher would cost the fleet a context switch per step.
  // Events (faults, collisions) and the end of the run still wake it.
  states_->SetWakes(false);
  contacts_->SetWakes(false);
  status_.SetWakes(false);
}

void Recorder::Take(Record& r, std::ostream* log) {
  for (auto& fleet : states_->Take()) {
    // A restarted physics publishes again the step it takes the run up at: recorded once.
    if (r.last_state_step && fleet.step <= *r.last_state_step) continue;
    const std::uint64_t expected = r.last_state_step ? *r.last_state_step + 1 : 0;
    if (fleet.step > expected) r.missed_state_steps.emplace_back(expected, fleet.step - 1);
    r.last_state_step = fleet.step;
    for (const auto& s : fleet.states) {
      const double t = static_cast<double>(s.stamp_ns) * 1e-9;
      r.states.push_back({t, s.step, s.vehicle_id, s.x_m, s.y_m, s.heading_rad, std::hypot(s.vx_mps, s.vy_mps)});
      r.last_t_s = std::max(r.last_t_s, t);
    }
  }
  for (auto& list : contacts_->Take()) {
    const double t = static_cast<double>(list.stamp_ns) * 1e-9;
    for (const auto& c : list.contacts) {
      r.contacts.push_back({t, list.step, c.contact_id, c.source, c.x_m, c.y_m, c.course_rad, c.speed_mps, c.radius_m});
    }
  }
  // Each writer's in its own partition: merged in time order (physics' first within a step).
  auto events = physics_events_.Take();
  for (auto& e : boat_events_.Take()) events.push_back(std::move(e));
  std::stable_sort(events.begin(), events.end(),
                   [](const msgs::Event& a, const msgs::Event& b) { return a.stamp_ns < b.stamp_ns; });
  // The launcher's own (faults, restarts) are recorded where they happen, so not read here.
  for (auto& e : events) {
    // Only this run's: a stray process on the same domain must not put events in its record.
    if (!known_.empty() && !known_.count(e.subject)) continue;
    const char* headline = e.kind == msgs::EventKind::kCollision                               ? " COLLISION "
                           : e.kind == msgs::EventKind::kMissionRejected                       ? " MISSION REJECTED by "
                           : e.kind == msgs::EventKind::kWatchdog                              ? " WATCHDOG "
                           : e.kind == msgs::EventKind::kInfo && e.other == "behind-the-clock" ? " LATE ANSWERS "
                                                                                               : nullptr;
    if (log && headline) {
      char t[32];
      std::snprintf(t, sizeof t, "t=%.1f s", static_cast<double>(e.stamp_ns) * 1e-9);
      *log << "  " << t << headline << e.subject << " " << e.other << ": " << e.detail << "\n";
    }
    r.events.push_back(std::move(e));
  }
  for (auto& s : status_.Take()) {
    r.statuses.push_back({static_cast<double>(s.stamp_ns) * 1e-9, s.vehicle_id, s.mode, s.phase, s.mission_revision,
                          s.failsafe, s.nearest_contact, s.nearest_contact_m, s.dead_end});
    const std::string id = s.vehicle_id;  // before the move: `a[k] = move(v)` evaluates v first
    r.status[id] = std::move(s);
  }
  for (auto& c : clock_->Take()) {
    if (c.finished && !r.finished) r.finished_step = c.step;
    r.finished = r.finished || c.finished;
  }
}

}  // namespace vfleet::launch
