#include "services/physics/physics_node.hpp"

#include <cmath>
#include <algorithm>
#include <limits>
#include <unordered_map>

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

// How long the run's first step waits for every reader of the fleet states to acknowledge them,
// and the slice of that wait between two heartbeats (the boats' physics lease is a second).
constexpr std::chrono::milliseconds kFirstStatesAckWait{2000};
constexpr std::chrono::milliseconds kAckWaitSlice{100};

Clock::Duration Span(double seconds) {
  return std::chrono::duration_cast<Clock::Duration>(std::chrono::duration<double>(seconds));
}

using service::Seconds;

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
      event_out_(transport::MakeWriter(bus, transport::EventTopicOf(transport::kPhysicsSource))),
      heartbeat_(bus, transport::kPhysicsHeartbeatTopic, "physics", clock),
      commands_in_(bus, transport::kActuatorCommandTopic, scenario_.BoatIds(),
                   service::LogForeign<msgs::ActuatorCommand>(who_, "a command")),
      contacts_in_(transport::MakeReader(bus, transport::kContactListTopic)),
      status_in_(bus, transport::kBoatStatusTopic, scenario_.BoatIds(),
                 service::LogForeign<msgs::BoatStatus>(who_, "a status")),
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
    boat.heard = clock_.Now();
    boats_.push_back(std::move(boat));
  }
  deadline_ = clock_.Now() + Span(options_.start_timeout_s);
}

std::vector<msgs::ActuatorCommand> PhysicsNode::TakeCommandSamples() {
  std::vector<msgs::ActuatorCommand> out = commands_in_.Take();
  for (auto& c : out) {
    if (!c.has_intent || (std::isfinite(c.intent_vx_mps) && std::isfinite(c.intent_vy_mps))) continue;
    // A broken controller's intent would poison every peer's prediction: not passed on.
    for (auto& b : boats_) {
      if (b.config.id != c.vehicle_id) continue;
      if (!b.warned_intent) service::Log(who_, c.vehicle_id + ": a command's intent is not finite; not passed on (reported once)");
      b.warned_intent = true;
    }
    c.has_intent = false;
  }
  return out;
}

void PhysicsNode::TakeStatuses() {
  for (const auto& s : status_in_.Take()) {
    acked_revision_[s.vehicle_id] = s.mission_revision;
    status_stamp_[s.vehicle_id] = s.stamp_ns;
  }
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
  // A run under way (a boat reports a state past the start): every boat that has answered
  // steps must have its answers in (each boat's come from its own writer, discovered on its
  // own, maybe after its status), so that the run is taken up with all of them rather than
  // started again from step 0. All of them: a writer's history arrives oldest first, and a
  // take-up from its first part would resume the run steps behind the boats, each then a step
  // timeout long. The status is of the newest state the boat answered, or of the one after it
  // that it holds (waiting for that step's contacts or wind).
  for (const auto& [id, stamp] : status_stamp_) {
    if (stamp == 0) continue;
    const auto kept = early_commands_.find(id);
    if (kept == early_commands_.end() || kept->second.empty()) return false;
    if (kept->second.rbegin()->second.stamp_ns + period_ns_ < stamp) return false;
  }
  // In lock-step every boat answered the step physics died in or the one before: a boat whose
  // newest answer is older is still receiving its history.
  if (lock_step() && !early_commands_.empty()) {
    std::uint64_t oldest = UINT64_MAX, newest = 0;
    for (const auto& [id, kept] : early_commands_) {
      if (kept.empty()) continue;
      oldest = std::min(oldest, kept.rbegin()->first);
      newest = std::max(newest, kept.rbegin()->first);
    }
    if (newest > oldest + 1) return false;
  }
  return fleet_out_->matched_readers() >= options_.expect_readers;
}

void PhysicsNode::ReportStart() {
  // Statuses matter for the start (the mission acks FleetReady waits for); from now on they are
  // taken with each step's commands and need no wake-up of their own.
  status_in_.SetWakes(false);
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
  // What its controller steered for at the step before, for the other boats' predictions.
  s.has_intent = boat.command.has_intent;
  s.intent_vx_mps = boat.command.intent_vx_mps;
  s.intent_vy_mps = boat.command.intent_vy_mps;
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
    wind_stamp_ns_ = w.stamp_ns;
    has_wind_ = true;
  }
  // The whole fleet in one sample for the boats (one delivery each, not one per boat), then
  // each state on the keyed per-vehicle topic for every other reader.
  msgs::FleetState fleet;
  fleet.stamp_ns = step_ * period_ns_;
  fleet.step = step_;
  for (const auto& b : boats_) fleet.states.push_back(StateOf(b));
  fleet.contact_sources = contacts_.LiveSources(step_);
  fleet.has_wind = has_wind_;
  fleet.wind_stamp_ns = wind_stamp_ns_;
  if (fleet.contact_sources.size() > msgs::kMaxContactSources) {
    if (!warned_sources_) {
      service::Log(who_, std::to_string(fleet.contact_sources.size()) + " contact sources: a fleet state names the first " +
                             std::to_string(msgs::kMaxContactSources) + " (boats may answer before the others' lists)");
    }
    warned_sources_ = true;
    fleet.contact_sources.resize(msgs::kMaxContactSources);
  }
  if (Result<bool> r = fleet_out_->Write(fleet); !r) service::Log(who_, ToString(r.errors()));
  // A boat that answered the step before owes an answer from now on: the watchdog counts its
  // silence from here (a silent one's keeps counting from its last answer, and one up at the
  // start that never answers from the first state it was sent).
  const Clock::TimePoint now = clock_.Now();
  for (auto& b : boats_) {
    const bool none_yet = b.command.step == std::numeric_limits<std::uint64_t>::max();
    if (none_yet ? !b.up || !b.sent_state : b.command.step + 1 >= step_) b.heard = now;
    b.sent_state = true;
  }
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
  // Each contact once, from its freshest report (two sources may report one vessel); the boats
  // are where physics has them, whatever a list says.
  std::unordered_map<std::string, std::size_t> index;
  std::vector<std::uint64_t> seen(boat_count, 0);
  for (std::size_t i = 0; i < boat_count; ++i) index.emplace(bodies[i].id, i);
  for (const msgs::ContactList* list : contacts_.At(step_)) {
    for (const auto& c : list->contacts) {
      if (c.stale) continue;
      auto [it, added] = index.emplace(c.contact_id, bodies.size());
      if (added) {
        bodies.push_back({c.contact_id, {c.x_m, c.y_m}, c.radius_m});
        seen.push_back(c.seen_ns);
      } else if (it->second >= boat_count && c.seen_ns > seen[it->second]) {
        bodies[it->second] = {c.contact_id, {c.x_m, c.y_m}, c.radius_m};
        seen[it->second] = c.seen_ns;
      }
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
      char detail[96];
      std::snprintf(detail, sizeof detail, "centres %.2f m apart, sizes %.2f + %.2f m", d, bodies[i].radius, bodies[j].radius);
      PublishEvent(msgs::EventKind::kCollision, bodies[i].id, bodies[j].id, detail, (bodies[i].p + bodies[j].p) / 2);
      service::Log(who_, "t=" + Seconds(static_cast<double>(step_ * period_ns_) * 1e-9) + " s: COLLISION " +
                             bodies[i].id + " / " + bodies[j].id + " (" + detail + ")");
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
  const Clock::TimePoint now = clock_.Now();
  for (auto& c : TakeCommandSamples()) {
    for (auto& b : boats_) {
      if (b.config.id != c.vehicle_id || c.step > step_) continue;
      b.up = true;
      b.heard = now;
      if (b.unattended) {
        b.unattended = false;
        ReportWatchdog(b.config.id, "back", "the controller answers again: its commands drive the hull");
      }
      if (c.step == step_ || !lock_step()) b.command = c;
      if (!lock_step() && c.step < step_) ReportLateAnswer(b, c.step);
    }
  }
  Watchdog();
}

void PhysicsNode::Watchdog() {
  const Clock::TimePoint now = clock_.Now();
  for (auto& b : boats_) {
    if (!Awaited(b) || now - b.heard < Span(scenario_.clock.watchdog_s)) continue;
    // An ESC or an autopilot whose controller goes silent: motor off, sheet out.
    b.unattended = true;
    const std::uint64_t answered = b.command.step;
    b.command = msgs::CommandOf(b.config.id, b.command.stamp_ns, answered, vehicle::UnattendedActuation());
    ReportWatchdog(b.config.id, "unattended",
                   "controller silent for " + Seconds(scenario_.clock.watchdog_s) + " s: motor stopped, sheet eased");
    if (lock_step() && stage_ == Stage::kAwaitingCommands && answered != step_) {
      ++stats_.late_steps;  // this step goes on without its answer, as if its wait had run out
      service::Log(who_, "step " + std::to_string(step_) + ": going on without " + b.config.id +
                             " (its watchdog took over), and no longer waiting for it until it answers again");
    }
  }
}

std::string PhysicsNode::LateAnswersText() const {
  if (stats_.late_answers == 0) return "";
  std::string who;
  for (const auto& b : boats_) {
    if (b.late_answers > 0) who += (who.empty() ? "" : ", ") + b.config.id + " " + std::to_string(b.late_answers);
  }
  return ", " + std::to_string(stats_.late_answers) + " answers came after their step (" + who + ")";
}

void PhysicsNode::ReportLateAnswer(Boat& b, std::uint64_t answered) {
  ++stats_.late_answers;
  if (b.late_answers++ > 0) return;
  // Once a boat: a clock too fast for the machine makes every answer late.
  const std::string detail = "its answer to step " + std::to_string(answered) +
                             " came after that step had been integrated on an older command (the boats do not " +
                             "keep up with the clock; a slower one, or lock-step, would)";
  service::Log(who_, b.config.id + ": " + detail);
  PublishEvent(msgs::EventKind::kInfo, b.config.id, "behind-the-clock", detail);
}

std::optional<Clock::TimePoint> PhysicsNode::NextWatchdogDue() const {
  std::optional<Clock::TimePoint> due;
  for (const auto& b : boats_) {
    if (!Awaited(b)) continue;
    const Clock::TimePoint at = b.heard + Span(scenario_.clock.watchdog_s);
    if (!due || at < *due) due = at;
  }
  return due;
}

void PhysicsNode::PublishEvent(msgs::EventKind kind, const std::string& subject, const std::string& other,
                               const std::string& detail, const Eigen::Vector2d& at) {
  msgs::Event e;
  e.stamp_ns = step_ * period_ns_;
  e.kind = kind;
  e.source = transport::kPhysicsSource;
  e.subject = subject;
  e.other = other;
  e.detail = detail.substr(0, msgs::kMaxTextLength);
  e.x_m = at.x();
  e.y_m = at.y();
  (void)event_out_->Write(e);
}

void PhysicsNode::ReportWatchdog(const std::string& boat, const std::string& what, const std::string& detail) {
  PublishEvent(msgs::EventKind::kWatchdog, boat, what, detail);
  service::Log(who_, "t=" + Seconds(static_cast<double>(step_ * period_ns_) * 1e-9) + " s: WATCHDOG " + boat + " " +
                         what + ": " + detail);
}

void PhysicsNode::BeginStep() {
  msgs::SimClock clock;
  clock.stamp_ns = step_ * period_ns_;
  clock.step = step_;
  clock.period_ns = period_ns_;
  clock.mode = scenario_.clock.mode;
  (void)clock_out_->Write(clock);
  contacts_in_->SetWakes(true);  // what this stage waits for
  stage_ = Stage::kAwaitingContacts;
  deadline_ = clock_.Now() + Span(scenario_.clock.step_timeout_s);
}

Clock::TimePoint PhysicsNode::DueTime() const {
  const double speed = scenario_.clock.mode == msgs::ClockMode::kScaled ? scenario_.clock.speed : 1.0;
  return run_start_ + Span(static_cast<double>(step_ + 1) * scenario_.clock.period_s / speed);
}

bool PhysicsNode::PollFleet() {
  TakeStatuses();
  // Commands before the first step come from a run under way (transient local): keep them.
  for (auto& c : TakeCommandSamples()) {
    auto& kept = early_commands_[c.vehicle_id];
    const std::uint64_t step = c.step;
    kept[step] = std::move(c);
    while (kept.size() > 16) kept.erase(kept.begin());
  }
  if (!FleetReady() && clock_.Now() < deadline_) return false;
  ReportStart();
  run_start_ = clock_.Now();
  if (TakeUp() && step_ > last_step_) {
    Finish();
    return true;
  }
  BeginStep();
  return true;
}

bool PhysicsNode::TakeUp() {
  // The newest step that every boat that has answered at all has answered.
  std::optional<std::uint64_t> common;
  for (const auto& [id, kept] : early_commands_) {
    if (kept.empty()) continue;
    common = std::min(common.value_or(UINT64_MAX), kept.rbegin()->first);
  }
  if (!common || *common > last_step_) return false;
  const std::uint64_t s = *common;
  const double t = static_cast<double>(s) * scenario_.clock.period_s;
  const vehicle::Environment sea{vehicle::Wind{scenario_.wind.from_rad, scenario_.wind.speed_mps},
                                 GustsOf(scenario_.wind), scenario_.current_mps};
  std::string who;
  for (auto& b : boats_) {
    auto it = early_commands_.find(b.config.id);
    if (it == early_commands_.end()) continue;
    // Its answer to step s (or the newest before it), and the state that answer echoes.
    auto at = it->second.upper_bound(s);
    if (at == it->second.begin()) continue;
    const msgs::ActuatorCommand& c = std::prev(at)->second;
    b.hull = vehicle::MakeHull(vehicle::DefaultBoatSetup(b.config.kind), msgs::AnsweredState(c), sea, t);
    b.command = c;
    b.up = true;
    b.heard = clock_.Now();
    who += " " + b.config.id;
  }
  early_commands_.clear();
  step_ = s;
  Integrate();
  ++step_;
  stats_.taken_up_at = s;
  service::Log(who_, "a run was under way: taken up after step " + std::to_string(s) + " (t=" + Seconds(t) +
                         " s) from the states the boats answered:" + who);
  return true;
}

bool PhysicsNode::PollContacts() {
  TakeContacts();
  // Lock-step waits for every broadcaster's list of this step; other modes take what is there.
  // A broadcaster never heard of at all is waited for once, not at every step (its process may
  // have refused to start); the first list heard makes the wait normal again.
  const bool awaited = !(contacts_.empty() && contacts_waited_out_);
  if (lock_step() && options_.expect_contacts && awaited && !contacts_.LiveSourcesReached(step_)) {
    if (!TimedOut("contacts")) return false;
    if (contacts_.empty()) {
      contacts_waited_out_ = true;
      service::Log(who_, "no contact list heard at all: stepping without one until a broadcaster is heard");
    }
  }
  PublishStates();
  if (!first_states_until_) first_states_until_ = clock_.Now() + kFirstStatesAckWait;
  DetectCollisions();
  // The next step's lists (published ahead) wait in their buffer while the boats answer.
  contacts_in_->SetWakes(false);
  stage_ = Stage::kAwaitingCommands;
  deadline_ = clock_.Now() + Span(scenario_.clock.step_timeout_s);
  return true;
}

bool PhysicsNode::FirstStatesAcknowledged() {
  if (first_states_acked_) return true;
  const auto left = std::clamp(std::chrono::duration_cast<std::chrono::nanoseconds>(*first_states_until_ - clock_.Now()),
                               std::chrono::nanoseconds(0), std::chrono::nanoseconds(kAckWaitSlice));
  const bool all = fleet_out_->WaitForAcknowledgments(left);
  if (!all && clock_.Now() < *first_states_until_) return false;
  if (!all) {
    service::Log(who_, "not every reader acknowledged the first fleet state within " +
                           std::to_string(kFirstStatesAckWait.count()) + " ms; going on (a reader may miss it)");
  }
  first_states_acked_ = true;
  return true;
}

bool PhysicsNode::PollCommands() {
  TakeCommands();
  // A reader that only listens (the launcher's record, vfleet-record, a viewer) can be matched by
  // the states' writer before it has matched the writer itself, and then asks for the states it
  // missed: transient local, they wait in the writer's history, but only 32 steps deep, which a
  // fast lock-step run outpaces. So the first step ends only once every reader has its states.
  if (!FirstStatesAcknowledged()) return false;
  if (lock_step()) {
    // Every boat that is up answers this step, but one the watchdog has taken over; a boat that
    // joins late, or comes back, is waited for again from its first answer on.
    bool answered = true;
    for (const auto& b : boats_) answered = answered && (!Awaited(b) || b.command.step == step_);
    if (!answered && !TimedOut("boat commands")) return false;
  } else if (clock_.Now() < DueTime()) {
    return false;
  } else if (const Clock::Duration behind = clock_.Now() - DueTime(); behind > Span(scenario_.clock.period_s)) {
    ++stats_.late_steps;  // the machine fell more than a period behind the wall clock
    if (stats_.late_steps <= 5 || stats_.late_steps % 100 == 0) {
      service::Log(who_, "step " + std::to_string(step_) + " late: " +
                             std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(behind).count()) +
                             " ms behind the wall clock (late step " + std::to_string(stats_.late_steps) +
                             (stats_.late_steps == 5 ? "; from now on every 100th is reported)" : ")"));
    }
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
  heartbeat_.Beat();  // alive, also while it waits for a peer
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
  // Woken when a silent boat's watchdog is due: in lock-step that ends the wait for it.
  if (const auto due = NextWatchdogDue(); due && stage_ == Stage::kAwaitingCommands) until = std::min(until, *due);
  const auto left = std::clamp(std::chrono::duration_cast<std::chrono::nanoseconds>(until - clock_.Now()),
                               std::chrono::nanoseconds(0), max_wait);
  if (stage_ == Stage::kAwaitingCommands && lock_step()) {
    // Woken by the last answer of the step, not by each (a late or restarted boat's extra
    // commands only wake it early).
    std::size_t owed = 0;
    for (const auto& b : boats_) owed += Awaited(b) && b.command.step != step_ ? 1 : 0;
    bus_.WaitForSamples(owed, left);
  } else {
    bus_.Wait(left);
  }
  Poll();
  return !finished();
}

RunStats PhysicsNode::stats() const {
  RunStats out = stats_;
  out.foreign_commands = commands_in_.foreign();
  out.foreign_statuses = status_in_.foreign();
  return out;
}

void PhysicsNode::Finish(bool hurry) {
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
  service::AwaitLastAcknowledgments(who_, {run_out_.get(), state_out_.get(), fleet_out_.get()}, hurry,
                                    "the end of the run");
  service::Log(who_, "finished at t=" + Seconds(static_cast<double>(clock.stamp_ns) * 1e-9) + " s, " +
                         std::to_string(stats_.collisions) + " collisions, " + std::to_string(stats_.late_steps) +
                         " late steps" + LateAnswersText());
  if (started) stats_.wall_s = std::chrono::duration<double>(clock_.Now() - run_start_).count();
}

}  // namespace vfleet::physics
