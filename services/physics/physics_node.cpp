#include "services/physics/physics_node.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <thread>

#include "common/core/angles.hpp"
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

std::string Seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", t);
  return buf;
}

}  // namespace

PhysicsNode::PhysicsNode(scenario::Scenario scenario, PhysicsOptions options, transport::Bus& bus)
    : scenario_(std::move(scenario)),
      options_(options),
      bus_(bus),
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
  for (const auto& b : scenario_.boats) {
    const vehicle::Wind mean{scenario_.wind.from_rad, scenario_.wind.speed_mps};
    Boat boat{b,
              b.kind == msgs::VehicleKind::kSailboat
                  ? decltype(Boat::model)(vehicle::SailboatModel(
                        vehicle::SailboatParams{}, vehicle::SailboatState{b.start.x(), b.start.y(), b.heading_rad, 0, 0},
                        vehicle::WindModel(mean, GustsOf(scenario_.wind)), scenario_.current_mps))
                  : decltype(Boat::model)(vehicle::MotorboatModel(
                        vehicle::MotorboatParams{}, vehicle::MotorboatState{b.start.x(), b.start.y(), b.heading_rad, 0, 0, 0},
                        scenario_.current_mps)),
              {},
              false,
              b.start};
    boat.command.vehicle_id = b.id;
    // No step answered yet: a placeholder numbered 0 would pass for the answer to step 0.
    boat.command.step = std::numeric_limits<std::uint64_t>::max();
    boat.command.motor_on = false;
    boat.command.sheet_rad = kPi / 2;
    boats_.push_back(std::move(boat));
  }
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

bool PhysicsNode::WaitUntil(const std::function<bool()>& done, const std::string& what) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(scenario_.clock.step_timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) {
      ++stats_.late_steps;
      service::Log(who_, "step " + std::to_string(step_) + ": timed out after " +
                             Seconds(scenario_.clock.step_timeout_s) + " s waiting for " + what + "; stepping anyway");
      return false;
    }
    bus_.Wait(std::chrono::milliseconds(20));
  }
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
  std::visit(
      [&](const auto& model) {
        const auto& st = model.state();
        s.x_m = st.x_m;
        s.y_m = st.y_m;
        s.heading_rad = st.heading_rad;
        s.yaw_rate_radps = st.yaw_rate_radps;
        if constexpr (std::is_same_v<std::decay_t<decltype(model)>, vehicle::SailboatModel>) {
          s.surge_mps = st.speed_mps;
        } else {
          s.surge_mps = st.surge_mps;
          s.sway_mps = st.sway_mps;
        }
      },
      boat.model);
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
    std::visit([&](const auto& m) { bodies.push_back({b.config.id, {m.state().x_m, m.state().y_m}, b.config.length_m / 2}); }, b.model);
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
    const msgs::ActuatorCommand& c = b.command;
    std::visit(
        [&](auto& model) {
          b.last_position = {model.state().x_m, model.state().y_m};
          if constexpr (std::is_same_v<std::decay_t<decltype(model)>, vehicle::SailboatModel>) {
            model.Step(dt, vehicle::SailboatInput{c.rudder_rad, c.sheet_rad});
          } else {
            model.Step(dt, vehicle::MotorboatInput{c.motor_on ? c.thrust_n : 0.0, c.steering_rad});
          }
        },
        b.model);
  }
  wind_.AdvanceTo(static_cast<double>(step_ + 1) * dt);
}

void PhysicsNode::DoStep(std::chrono::steady_clock::time_point start) {
  const bool lock_step = scenario_.clock.mode == msgs::ClockMode::kLockStep;
  msgs::SimClock clock;
  clock.stamp_ns = step_ * period_ns_;
  clock.step = step_;
  clock.period_ns = period_ns_;
  clock.mode = scenario_.clock.mode;
  (void)clock_out_->Write(clock);

  auto take_contacts = [&] {
    for (auto& list : contacts_in_->Take()) contacts_.Add(std::move(list));
  };
  if (lock_step && options_.expect_contacts) {
    WaitUntil([&] {
      take_contacts();
      return contacts_.EveryoneReached(step_);
    }, "contacts");
  } else {
    take_contacts();
  }
  PublishStates();
  DetectCollisions();

  auto take_commands = [&] {
    for (auto& c : commands_in_->Take()) {
      for (auto& b : boats_) {
        if (b.config.id != c.vehicle_id || c.step > step_) continue;
        b.up = true;
        if (c.step == step_ || lock_step == false) b.command = c;
      }
    }
  };
  if (lock_step) {
    WaitUntil([&] {
      take_commands();
      for (const auto& b : boats_) {
        if (b.up && b.command.step != step_) return false;
      }
      return true;
    }, "boat commands");
    // A boat that joins late answers a step for the first time: it is waited for from then on.
  } else {
    const double speed = scenario_.clock.mode == msgs::ClockMode::kScaled ? scenario_.clock.speed : 1.0;
    const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(static_cast<double>(step_ + 1) * scenario_.clock.period_s / speed));
    while (std::chrono::steady_clock::now() < due) {
      bus_.Wait(std::chrono::duration_cast<std::chrono::nanoseconds>(due - std::chrono::steady_clock::now()));
      take_commands();
    }
  }
  TakeStatuses();
  Integrate();
  ++stats_.steps;
  ++step_;
}

void PhysicsNode::Finish() {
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
}

}  // namespace vfleet::physics
