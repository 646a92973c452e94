#include "services/physics/physics_node.hpp"

#include <cmath>
#include <algorithm>
#include <limits>

#include "common/core/angles.hpp"
#include "common/msgs/vessel_messages.hpp"
#include "services/common/service_support.hpp"

namespace vfleet::physics {

namespace {

vehicle::GustParams GustsOf(const scenario::WindConfig& w) {
  vehicle::GustParams g;
  g.speed_std_mps = w.gust_mps;
  g.direction_std_rad = w.gust_mps > 0 ? DegToRad(5.0) * w.gust_mps : 0.0;
  g.seed = w.seed;
  return g;
}

Clock::Duration Span(double seconds) {
  return std::chrono::duration_cast<Clock::Duration>(std::chrono::duration<double>(seconds));
}

std::string Seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", t);
  return buf;
}

}  // namespace

PhysicsNode::PhysicsNode(scenario::Scenario scenario, PhysicsOptions options, transport::Bus& bus, Clock& clock)
    : scenario_(std::move(scenario)),
      options_(options),
      bus_(bus),
      clock_(clock),
      clock_out_(transport::MakeWriter(bus, transport::kSimClockTopic)),
      run_out_(transport::MakeWriter(bus, transport::kRunStateTopic)),
      fleet_out_(transport::MakeWriter(bus, transport::kFleetStateTopic)),
      wind_out_(transport::MakeWriter(bus, transport::kWindTopic)),
      state_out_(transport::MakeWriter(bus, transport::kVehicleStateTopic)),
      event_out_(transport::MakeWriter(bus, transport::kEventTopic)),
      commands_in_(transport::MakeReader(bus, transport::kActuatorCommandTopic)),
      contacts_in_(transport::MakeReader(bus, transport::kContactListTopic)),
      status_in_(transport::MakeReader(bus, transport::kBoatStatusTopic)),
      wind_(vehicle::Wind{scenario_.wind.from_rad, scenario_.wind.speed_mps}, GustsOf(scenario_.wind)) {
  period_ns_ = static_cast<std::uint64_t>(std::llround(scenario_.clock.period_s * 1e9));
  const double duration = options_.duration_s.value_or(scenario_.clock.duration_s);
  last_step_ = static_cast<std::uint64_t>(std::floor(duration / scenario_.clock.period_s + 1e-9));
  const vehicle::Environment sea{vehicle::Wind{scenario_.wind.from_rad, scenario_.wind.speed_mps},
                                 GustsOf(scenario_.wind), scenario_.current_mps};
  for (const auto& b : scenario_.boats) {
    vehicle::HullState start;
    start.x_m = b.start.x();
    start.y_m = b.start.y();
    start.heading_rad = b.heading_rad;
    Boat boat{b, vehicle::MakeHull(vehicle::DefaultBoatSetup(b.kind), start, sea), {}, false, b.start};
    // No step answered yet: a placeholder numbered 0 would pass for the answer to step 0.
    boat.command = msgs::CommandOf(b.id, 0, std::numeric_limits<std::uint64_t>::max(), vehicle::UnattendedActuation());
    boats_.push_back(std::move(boat));
  }
  deadline_ = clock_.Now() + Span(options_.start_timeout_s);
}

void PhysicsNode::TakeStatuses() {
  for (const auto& s : status_in_->Take()) acked_revision_[s.vehicle_id] = s.mission_revision;
}

bool PhysicsNode::FleetReady() {
  // Every boat due at the start is up, and has acknowledged its mission if it has one.
  for (const auto& b : boats_) {
    if (b.config.start_delay_s > 0) continue;
    const auto it = acked_revision_.find(b.config.id);
    if (it == acked_revision_.end()) return false;
    if (b.config.mission && it->second == 0) return false;
  }
  if (options_.expect_contacts && contacts_in_->matched_writers() == 0) return false;
  return fleet_out_->matched_readers() >= options_.expect_readers;
}

void PhysicsNode::ReportStart() {
  msgs::SimClock start;
  start.period_ns = period_ns_;
  start.mode = scenario_.clock.mode;
  (void)run_out_->Write(start);
  // Every boat that is up now is waited for from step 0, so that lock-step runs start alike;
  // the others join when they first answer.
  for (auto& b : boats_) b.up = acked_revision_.count(b.config.id) > 0;
  std::string missing;
  for (const auto& b : boats_) {
    if (b.config.start_delay_s > 0) continue;
    const auto it = acked_revision_.find(b.config.id);
    if (it == acked_revision_.end()) missing += " " + b.config.id + "(not up)";
    else if (b.config.mission && it->second == 0) missing += " " + b.config.id + "(no mission ack)";
  }
  if (fleet_out_->matched_readers() < options_.expect_readers) {
    missing += " " + std::to_string(options_.expect_readers - fleet_out_->matched_readers()) + " state reader(s)";
  }
  if (!missing.empty()) service::Log(who_, "starting without:" + missing);
  service::Log(who_, "scenario '" + scenario_.name + "': " + std::to_string(boats_.size()) + " boats, " +
                         std::to_string(last_step_) + " steps of " + Seconds(scenario_.clock.period_s) + " s");
}

bool PhysicsNode::TimedOut(const char* what) {
  if (clock_.Now() < deadline_) return false;
  ++stats_.late_steps;
  service::Log(who_, "step " + std::to_string(step_) + ": timed out after " + Seconds(scenario_.clock.step_timeout_s) +
                         " s waiting for " + what + "; stepping anyway");
  return true;
}

msgs::VehicleState PhysicsNode::StateOf(const Boat& boat) const {
  msgs::VehicleState s;
  s.vehicle_id = boat.config.id;
  s.stamp_ns = step_ * period_ns_;
  s.step = step_;
  s.fleet_count = static_cast<std::uint32_t>(boats_.size());
  s.kind = boat.config.kind;
  s.length_m = boat.config.length_m;
  msgs::SetHullState(boat.hull->state(), s);
  // Velocity over ground, as the last period actually moved the boat (current and leeway in).
  const Eigen::Vector2d now(s.x_m, s.y_m);
  const Eigen::Vector2d v = step_ == 0 ? Eigen::Vector2d(s.surge_mps * std::cos(s.heading_rad), s.surge_mps * std::sin(s.heading_rad))
                                       : Eigen::Vector2d((now - boat.last_position) / scenario_.clock.period_s);
  s.vx_mps = v.x();
  s.vy_mps = v.y();
  return s;
}

void PhysicsNode::PublishStates() {
  // The measured wind at 1 Hz (a filtered anemometer reading), and at the first step.
  const std::uint64_t steps_per_second = std::max<std::uint64_t>(1, 1'000'000'000ULL / std::max<std::uint64_t>(period_ns_, 1));
  if (step_ % steps_per_second == 0) {
    msgs::Wind w;
    w.stamp_ns = step_ * period_ns_;
    const vehicle::Wind now = wind_.At(static_cast<double>(step_) * scenario_.clock.period_s);
    w.from_rad = now.from_rad;
    w.speed_mps = now.speed_mps;
    (void)wind_out_->Write(w);
  }
  // The whole fleet in one sample for the boats (one delivery each, not one per boat), then
  // each state on the keyed per-vehicle topic for every other reader.
  msgs::FleetState fleet;
  fleet.stamp_ns = step_ * period_ns_;
  fleet.step = step_;
  for (const auto& b : boats_) fleet.states.push_back(StateOf(b));
  if (Result<bool> r = fleet_out_->Write(fleet); !r) service::Log(who_, ToString(r.errors()));
  for (const auto& s : fleet.states) {
    if (Result<bool> r = state_out_->Write(s); !r) service::Log(who_, ToString(r.errors()));
  }
}

void PhysicsNode::DetectCollisions() {
  struct Body {
    std::string id;
    Eigen::Vector2d p;
    double radius;
  };
  std::vector<Body> bodies;
  for (const auto& b : boats_) {
    const vehicle::HullState h = b.hull->state();
    bodies.push_back({b.config.id, {h.x_m, h.y_m}, b.config.length_m / 2});
  }
  const std::size_t boat_count = bodies.size();
  for (const msgs::ContactList* list : contacts_.At(step_)) {
    for (const auto& c : list->contacts) {
      bool is_boat = false;
      for (const auto& b : boats_) is_boat = is_boat || b.config.id == c.contact_id;
      if (!is_boat && !c.stale) bodies.push_back({c.contact_id, {c.x_m, c.y_m}, c.radius_m});
    }
  }
  std::set<std::pair<std::string, std::string>> touching;
  for (std::size_t i = 0; i < boat_count; ++i) {
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      const double d = (bodies[i].p - bodies[j].p).norm();
      if (d >= bodies[i].radius + bodies[j].radius) continue;
      const auto pair = std::make_pair(bodies[i].id, bodies[j].id);
      touching.insert(pair);
      if (touching_.count(pair)) continue;  // one event per encounter
      ++stats_.collisions;
      msgs::Event e;
      e.stamp_ns = step_ * period_ns_;
      e.kind = msgs::EventKind::kCollision;
      e.source = "physics";
      e.subject = bodies[i].id;
      e.other = bodies[j].id;
      e.x_m = (bodies[i].p.x() + bodies[j].p.x()) / 2;
      e.y_m = (bodies[i].p.y() + bodies[j].p.y()) / 2;
      char detail[96];
      std::snprintf(detail, sizeof detail, "centres %.2f m apart, sizes %.2f + %.2f m", d, bodies[i].radius, bodies[j].radius);
      e.detail = detail;
      (void)event_out_->Write(e);
      service::Log(who_, "t=" + Seconds(static_cast<double>(e.stamp_ns) * 1e-9) + " s: COLLISION " + e.subject + " / " + e.other + " (" + detail + ")");
    }
  }
  touching_ = std::move(touching);
}

void PhysicsNode::Integrate() {
  const double dt = scenario_.clock.period_s;
  for (auto& b : boats_) {
    const vehicle::HullState h = b.hull->state();
    b.last_position = {h.x_m, h.y_m};
    b.hull->Step(dt, msgs::ActuationOf(b.command));
  }
  wind_.AdvanceTo(static_cast<double>(step_ + 1) * dt);
}

void PhysicsNode::TakeContacts() {
  for (auto& list : contacts_in_->Take()) contacts_.Add(std::move(list));
}

void PhysicsNode::TakeCommands() {
  for (auto& c : commands_in_->Take()) {
    for (auto& b : boats_) {
      if (b.config.id != c.vehicle_id || c.step > step_) continue;
      b.up = true;
      if (c.step == step_ || !lock_step()) b.command = c;
    }
  }
}

void PhysicsNode::BeginStep() {
  msgs::SimClock clock;
  clock.stamp_ns = step_ * period_ns_;
  clock.step = step_;
  clock.period_ns = period_ns_;
  clock.mode = scenario_.clock.mode;
  (void)clock_out_->Write(clock);
  stage_ = Stage::kAwaitingContacts;
  deadline_ = clock_.Now() + Span(scenario_.clock.step_timeout_s);
}

Clock::TimePoint PhysicsNode::DueTime() const {
  const double speed = scenario_.clock.mode == msgs::ClockMode::kScaled ? scenario_.clock.speed : 1.0;
  return run_start_ + Span(static_cast<double>(step_ + 1) * scenario_.clock.period_s / speed);
}

bool PhysicsNode::PollFleet() {
  TakeStatuses();
  if (!FleetReady() && clock_.Now() < deadline_) return false;
  ReportStart();
  run_start_ = clock_.Now();
  BeginStep();
  return true;
}

bool PhysicsNode::PollContacts() {
  TakeContacts();
  // Lock-step waits for every broadcaster's list of this step; other modes take what is there.
  if (lock_step() && options_.expect_contacts && !contacts_.EveryoneReached(step_) && !TimedOut("contacts")) {
    return false;
  }
  PublishStates();
  DetectCollisions();
  stage_ = Stage::kAwaitingCommands;
  deadline_ = clock_.Now() + Span(scenario_.clock.step_timeout_s);
  return true;
}

bool PhysicsNode::PollCommands() {
  TakeCommands();
  if (lock_step()) {
    // Every boat that is up answers this step; a boat that joins late answers a step for the
    // first time and is waited for from then on.
    bool answered = true;
    for (const auto& b : boats_) answered = answered && (!b.up || b.command.step == step_);
    if (!answered && !TimedOut("boat commands")) return false;
  } else if (clock_.Now() < DueTime()) {
    return false;
  }
  TakeStatuses();
  Integrate();
  ++stats_.steps;
  ++step_;
  if (step_ > last_step_) {
    Finish();
  } else {
    BeginStep();
  }
  return true;
}

bool PhysicsNode::Poll() {
  bool moved = false;
  for (;;) {
    bool now = false;
    switch (stage_) {
      case Stage::kWaitingForFleet: now = PollFleet(); break;
      case Stage::kAwaitingContacts: now = PollContacts(); break;
      case Stage::kAwaitingCommands: now = PollCommands(); break;
      case Stage::kFinished: return moved;
    }
    if (!now) return moved;
    moved = true;
  }
}

bool PhysicsNode::Spin(std::chrono::nanoseconds max_wait) {
  Poll();
  if (finished()) return false;
  Clock::TimePoint until = deadline_;
  if (stage_ == Stage::kAwaitingCommands && !lock_step()) until = std::min(until, DueTime());
  const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(until - clock_.Now());
  bus_.Wait(std::clamp(left, std::chrono::nanoseconds(0), max_wait));
  Poll();
  return !finished();
}

RunStats PhysicsNode::stats() const { return stats_; }

void PhysicsNode::Finish() {
  if (stage_ == Stage::kFinished) return;
  const bool started = stage_ != Stage::kWaitingForFleet;
  stage_ = Stage::kFinished;
  msgs::SimClock clock;
  clock.stamp_ns = step_ * period_ns_;
  clock.step = step_;
  clock.period_ns = period_ns_;
  clock.mode = scenario_.clock.mode;
  clock.finished = true;
  (void)clock_out_->Write(clock);
  (void)run_out_->Write(clock);
  // The end of the run must reach everyone before this process (and its writers) go away.
  if (!run_out_->WaitForAcknowledgments(std::chrono::seconds(5)) ||
      !state_out_->WaitForAcknowledgments(std::chrono::seconds(5)) ||
      !fleet_out_->WaitForAcknowledgments(std::chrono::seconds(5))) {
    service::Log(who_, "not every reader acknowledged the end of the run within 5 s");
  }
  service::Log(who_, "finished at t=" + Seconds(static_cast<double>(clock.stamp_ns) * 1e-9) + " s, " +
                         std::to_string(stats_.collisions) + " collisions, " + std::to_string(stats_.late_steps) +
                         " late steps");
  if (started) stats_.wall_s = std::chrono::duration<double>(clock_.Now() - run_start_).count();
}

}  // namespace vfleet::physics
