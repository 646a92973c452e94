#include "services/boat/boat_node.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "common/core/angles.hpp"
#include "common/core/number_text.hpp"
#include "common/mission/mission_digest.hpp"
#include "common/mission/validate_mission.hpp"
#include "common/msgs/vessel_messages.hpp"
#include "services/common/service_support.hpp"

namespace vfleet::boat {
namespace {

// Return home: a long-range attractive point at home, enlarged k times, and the
// contacts kept away: {add: [{shift: {x, y, of: {scale: {k, of: attract_point_long}}}},
// {repel_contacts: {k: 30, range_m: 60}}]}.
// A sailboat's is seen through the no-go projection of the measured wind
// ({project_wind: {of: ...}}), so that it beats up to a home that lies upwind.
field::Field HomeField(const Eigen::Vector2d& home, double k, bool sailboat) {
  field::FieldSpec spec;
  const std::uint32_t o = sailboat ? 1 : 0;  // the indices below the projection
  if (sailboat) spec.nodes.push_back({field::ProjectWind{}, {1}});
  spec.nodes.push_back({field::Add{}, {o + 1, o + 4}});
  spec.nodes.push_back({field::Shift{home.x(), home.y()}, {o + 2}});
  spec.nodes.push_back({field::Scale{k}, {o + 3}});
  spec.nodes.push_back({field::AttractPointLong{}, {}});
  spec.nodes.push_back({field::RepelContacts{30, 60}, {}});
  return field::Compile(spec).value();
}

// What a mission accepted in `mode` waits for, for the log ("" when it runs at once).
std::string StaysText(msgs::BoatMode mode) {
  switch (mode) {
    case msgs::BoatMode::kAborted:
      return "; the boat stays aborted";
    case msgs::BoatMode::kStopped:
      return "; the boat stays stopped until resumed";
    case msgs::BoatMode::kHome:
      return "; the boat goes on home until resumed";
    default:
      return "";
  }
}

std::uint64_t DrawInstance() {
  std::random_device device;
  const auto now = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  const std::uint64_t drawn = (static_cast<std::uint64_t>(device()) << 32) ^ device() ^ now;
  return drawn == 0 ? 1 : drawn;
}

using service::Seconds;

}  // namespace

BoatNode::BoatNode(BoatConfig config, transport::Bus& bus, Clock& clock)
    : config_(std::move(config)),
      who_("vfleet-boat " + config_.id),
      bus_(bus),
      clock_(clock),
      started_at_(clock.Now()),
      fleet_in_(transport::MakeReader(bus, transport::kFleetStateTopic)),
      wind_in_(transport::MakeReader(bus, transport::kWindTopic)),
      // With a contact range, its own lists (in its partition), else every contact's (in the
      // default one). Another boat's list among them is a fault or a forgery: it would make this
      // boat wait for or act on the wrong contacts.
      contacts_in_(bus, config_.contacts.range_m > 0 ? transport::kBoatContactsTopic : transport::kContactListTopic,
                   {config_.contacts.range_m > 0 ? config_.id : std::string()},
                   service::LogForeign<msgs::ContactList>(who_, "a contact list")),
      missions_in_(transport::MakeReader(bus, transport::kMissionTopic)),
      commands_in_(transport::MakeReader(bus, transport::kFleetCommandTopic)),
      run_in_(transport::MakeReader(bus, transport::kRunStateTopic)),
      heartbeat_in_(transport::MakeReader(bus, transport::kShoreHeartbeatTopic)),
      physics_heartbeat_in_(transport::MakeReader(bus, transport::kPhysicsHeartbeatTopic)),
      status_in_(transport::MakeReader(bus, transport::StatusTopicOf(config_.id))),
      command_out_(transport::MakeWriter(bus, transport::CommandTopicOf(config_.id))),
      status_out_(transport::MakeWriter(bus, transport::StatusTopicOf(config_.id))),
      events_out_(transport::MakeWriter(bus, transport::EventTopicOf(config_.id))),
      helm_(vehicle::MakeHelm(config_.setup ? *config_.setup : vehicle::DefaultBoatSetup(config_.kind))) {
  if (config_.instance == 0) config_.instance = DrawInstance();
  if (config_.contacts.range_m > 0) {
    service::Log(who_, "hears the contacts within " + ShortNumber(config_.contacts.range_m) + " m, from lists of its own");
  }
  // Taken at every pass: their writers' liveliness, and a claim's rival, need no wake-up of
  // their own (docs/dds.md §7).
  heartbeat_in_->SetWakes(false);
  physics_heartbeat_in_->SetWakes(false);
  status_in_->SetWakes(false);
  (void)monitor_.Configure(mission::EffectiveFailsafes(mission::MissionSpec{}));
  status_.vehicle_id = config_.id;
  status_.instance = config_.instance;
  PublishStatus(0);  // "here, no mission yet": the shore and physics see the boat is up
}

bool BoatNode::Spin(std::chrono::nanoseconds max_wait) {
  Receive();
  if (!refusal_.empty()) return false;
  if (!status_.id_claimed && clock_.Now() - started_at_ >= config_.claim_window) {
    status_.id_claimed = true;  // nobody else held the id meanwhile: it is this process's
    status_dirty_ = true;
    status_in_.reset();  // the claim is settled: newcomers refuse on seeing this one's status
    service::Log(who_, "holds boat id '" + config_.id + "' (no other process claimed it within " +
                           std::to_string(config_.claim_window.count()) + " ms)");
  }
  if (pending_ && StepReady()) Answer();
  CheckFailsafes(LastStamp());
  if (status_dirty_) PublishStatus(pending_ ? pending_->stamp_ns : last_status_ns_);
  if (finished_) return false;
  // A state's other inputs (contact lists, the wind) wake the boat only while a state waits for
  // them: between states they arrive ahead (lock-step publishes the next step's lists early)
  // and are taken with the state, one wake-up per step instead of one per sample.
  if (inputs_wake_ != pending_.has_value()) {
    inputs_wake_ = pending_.has_value();
    contacts_in_.SetWakes(inputs_wake_);
    wind_in_->SetWakes(inputs_wake_);
  }
  // With a state pending, wake up soon to re-check the wait deadline.
  bus_.Wait(pending_ ? std::min<std::chrono::nanoseconds>(max_wait, std::chrono::milliseconds(5)) : max_wait);
  Receive();
  if (!refusal_.empty()) return false;
  if (pending_ && StepReady()) Answer();
  return !finished_;
}

void BoatNode::Receive() {
  const Clock::TimePoint now = clock_.Now();
  for (auto& c : run_in_->Take()) {
    finished_ = finished_ || c.finished;
    lock_step_ = c.mode == msgs::ClockMode::kLockStep;
  }
  if (status_in_) {
    for (auto& s : status_in_->Take()) OnStatus(s);
  }
  for (auto& w : wind_in_->Take()) wind_ = w;
  for (auto& list : contacts_in_.Take()) contact_lists_.Add(std::move(list));
  if (!heartbeat_in_->Take().empty()) heartbeat_heard_ = now;
  (void)physics_heartbeat_in_->Take();  // its writer's liveliness is what counts
  for (auto& m : missions_in_->Take()) {
    if (m.vehicle_id == config_.id) OnMission(m);
  }
  for (auto& c : commands_in_->Take()) {
    if (c.target == config_.id || c.target == "*") OnCommand(c);
  }
  for (auto& fleet : fleet_in_->Take()) {
    for (const auto& s : fleet.states) {
      if (s.vehicle_id != config_.id) continue;
      state_heard_ = now;
      if (!home_) {
        home_ = config_.home.value_or(Eigen::Vector2d(s.x_m, s.y_m));
        home_field_ = HomeField(*home_, config_.home_attraction_k, config_.kind == vehicle::VesselKind::kSailboat);
      }
      // A step answered already (a restarted physics asks again): the same answer, not a
      // second thought, so that the run goes on as it would have.
      if (last_answer_ && s.step <= last_answer_->step) {
        if (s.step == last_answer_->step) (void)command_out_->Write(*last_answer_);
        continue;
      }
      if (!pending_ || s.step > pending_->step) {
        // A newer state replaces one not yet answered (real time moves on), but the wait for
        // its inputs started with the older one.
        if (!pending_) pending_since_ = now;
        pending_ = s;
        pending_fleet_ = fleet;
      }
    }
  }
}

void BoatNode::OnStatus(const msgs::BoatStatus& s) {
  if (s.vehicle_id != config_.id || s.instance == config_.instance || !refusal_.empty()) return;
  // Another process runs under this id (statuses are read only during the claim window). The
  // newcomer gives way: it refuses if the rival has held the id through its window (or, both
  // new, if the rival has the lower instance). The other goes on, and reports the rival.
  if (!status_.id_claimed && (s.id_claimed || s.instance < config_.instance)) {
    refusal_ = "boat id '" + config_.id + "' is taken: another vfleet-boat (instance " + std::to_string(s.instance) +
               ") already runs it on this domain";
    service::Log(who_, "REFUSING to run: " + refusal_);
    PublishEvent(msgs::EventKind::kInfo, s.stamp_ns, "id-taken", refusal_, 0, 0);
    return;
  }
  if (!rivals_reported_[s.instance]) {
    rivals_reported_[s.instance] = true;
    const std::string what = "a second process (instance " + std::to_string(s.instance) + ") claims boat id '" +
                             config_.id + "'; it should refuse, this one goes on";
    service::Log(who_, what);
    PublishEvent(msgs::EventKind::kInfo, last_status_ns_, "id-claimed", what, 0, 0);
  }
}

void BoatNode::OnMission(const msgs::Mission& m) {
  if (m.revision <= active_revision() || m.revision == status_.rejected_revision) return;
  // Only a process that runs no mission yet takes up where the boat stood: a restarted one.
  const mission::ResumePoint resume = mission_ ? mission::ResumePoint{} : m.resume;
  Result<mission::MissionController> controller = mission::MissionController::Create(m.spec, resume);
  const std::uint64_t now = pending_ ? pending_->stamp_ns : last_status_ns_;
  if (!controller) {
    status_.rejected_revision = m.revision;
    status_.rejection = ToString(controller.errors()).substr(0, msgs::kMaxTextLength);
    service::Log(who_, "mission '" + m.spec.name + "' revision " + std::to_string(m.revision) +
                           " REJECTED, keeping revision " + std::to_string(active_revision()) + ":\n  " +
                           ToString(controller.errors()));
    PublishEvent(msgs::EventKind::kMissionRejected, now, m.spec.name, status_.rejection, 0, 0);
  } else {
    mission_ = std::move(controller).value();
    active_revision_ = m.revision;
    // A new mission changes what the boat does, not whether it does it: a stopped boat, or one
    // sent home, takes it up on resume, and an aborted one stays aborted.
    if (mode_ == msgs::BoatMode::kIdle) mode_ = msgs::BoatMode::kAuto;
    failsafe_phase_ = false;
    status_.mission_name = m.spec.name;
    status_.mission_digest = mission::MissionDigest(m.spec);
    for (const auto& change : monitor_.Configure(mission::EffectiveFailsafes(m.spec))) {
      PublishEvent(msgs::EventKind::kFailsafeExited, now, std::string(mission::FailsafeName(change.failsafe.trigger)),
                   change.why, 0, 0);
    }
    status_.failsafe.clear();
    service::Log(who_, "mission '" + m.spec.name + "' revision " + std::to_string(m.revision) + " accepted (" +
                           std::to_string(m.spec.phases.size()) + " phases)" +
                           (mission_->resumed() ? ", resuming phase '" + mission_->phase() + "'" : "") +
                           StaysText(mode_));
    PublishEvent(msgs::EventKind::kMissionAccepted, now, m.spec.name, "revision " + std::to_string(m.revision), 0, 0);
  }
  reported_mode_ = mode_;
  status_dirty_ = true;
}

void BoatNode::OnCommand(const msgs::FleetCommand& c) {
  status_.command_sequence = c.sequence;
  status_dirty_ = true;
  if (c.sequence != 0) {
    if (std::find(recent_commands_.begin(), recent_commands_.end(), c.sequence) != recent_commands_.end()) return;
    if (recent_commands_.size() >= 32) recent_commands_.erase(recent_commands_.begin());
    recent_commands_.push_back(c.sequence);
  }
  switch (c.kind) {
    case msgs::FleetCommandKind::kStop:
      if (mode_ != msgs::BoatMode::kAborted) mode_ = msgs::BoatMode::kStopped;
      break;
    case msgs::FleetCommandKind::kResume:
      if (mode_ != msgs::BoatMode::kAborted) mode_ = mission_ ? msgs::BoatMode::kAuto : msgs::BoatMode::kIdle;
      operator_commands_.push_back("resume");
      break;
    case msgs::FleetCommandKind::kReturnHome:
      if (mode_ != msgs::BoatMode::kAborted) mode_ = msgs::BoatMode::kHome;
      break;
    case msgs::FleetCommandKind::kAbort:
      mode_ = msgs::BoatMode::kAborted;
      break;
    case msgs::FleetCommandKind::kOperator:
      if (operator_commands_.size() >= kKeptOperatorCommands) {
        service::Log(who_, "operator command '" + operator_commands_.front() +
                               "' dropped: " + std::to_string(kKeptOperatorCommands) + " wait for the mission to run");
        operator_commands_.erase(operator_commands_.begin());
      }
      operator_commands_.push_back(c.argument);
      break;
  }
  service::Log(who_, "fleet command " + std::to_string(static_cast<int>(c.kind)) +
                         (c.argument.empty() ? "" : " '" + c.argument + "'"));
  reported_mode_ = mode_;
  status_dirty_ = true;
}

bool BoatNode::StepReady() const {
  if (clock_.Now() - pending_since_ >= config_.wait_for_step) return true;
  // A process that comes up in a run under way (restarted, or started late) waits for its
  // mission (transient local, from another writer than the state's) before its first answer,
  // rather than answering as an idle boat.
  if (!mission_ && pending_->step > 0 && !last_answer_) return false;
  // The wind measurement physics published with (or before) this state: samples of two
  // writers may arrive in either order.
  if (pending_fleet_.has_wind && (!wind_ || wind_->stamp_ns < pending_fleet_.wind_stamp_ns)) return false;
  // Every contact source that keeps up must have published this step's list, and so must every
  // source physics had heard from (which a process new to the run may not have discovered yet).
  return contact_lists_.LiveSourcesHave(pending_->step) &&
         contact_lists_.Have(pending_fleet_.contact_sources, pending_->step);
}

std::uint64_t BoatNode::LastStamp() const noexcept {
  if (pending_) return pending_->stamp_ns;
  return last_answer_ ? last_answer_->stamp_ns : 0;
}

void BoatNode::CheckFailsafes(std::uint64_t stamp_ns) {
  LinkReadings r;
  r.now = clock_.Now();
  r.shore_heard = heartbeat_heard_;
  r.shore_alive = [this] { return heartbeat_in_->alive_writers() > 0; };
  r.state_heard = state_heard_;
  r.state_alive = [this] { return physics_heartbeat_in_->alive_writers() > 0; };
  r.lock_step = lock_step_;
  for (const msgs::ContactList* list : contact_lists_.Newest()) {
    const double age = list->stamp_ns < stamp_ns ? static_cast<double>(stamp_ns - list->stamp_ns) * 1e-9 : 0.0;
    r.contacts_age_s = std::max(r.contacts_age_s.value_or(0.0), age);
  }
  for (const auto& change : monitor_.Update(r)) {
    const std::string name(mission::FailsafeName(change.failsafe.trigger));
    const std::string action(mission::FailsafeActionName(change.failsafe.action));
    const std::string what = change.entered ? change.why + ": " + action +
                                                  (change.failsafe.phase.empty() ? "" : " '" + change.failsafe.phase + "'")
                                            : change.why;
    service::Log(who_, "failsafe " + name + (change.entered ? " ENTERED: " : " ended: ") + what);
    PublishEvent(change.entered ? msgs::EventKind::kFailsafeEntered : msgs::EventKind::kFailsafeExited, stamp_ns, name,
                 what, last_answer_ ? last_answer_->answered_x_m : 0, last_answer_ ? last_answer_->answered_y_m : 0);
    status_.failsafe = monitor_.ActiveNames();
    status_.failsafe_since_ns = stamp_ns;
    status_dirty_ = true;
    // Without a state there is nothing to answer: outside lock-step (where the hull moves on in
    // real time) the helm is let go at once, motor stopped and sheet eased.
    if (change.entered && change.failsafe.trigger == mission::FailsafeTrigger::kStaleState && !lock_step_ &&
        last_answer_) {
      msgs::ActuatorCommand release = msgs::CommandOf(config_.id, last_answer_->stamp_ns, last_answer_->step,
                                                      vehicle::UnattendedActuation());
      (void)command_out_->Write(release);
    }
  }
}

void BoatNode::ApplyFailsafes(const mission::Situation& situation, mission::Decision& d, bool& halted) {
  // Contacts before the shore: the more urgent of two.
  const mission::Failsafe* f = nullptr;
  for (auto trigger : {mission::FailsafeTrigger::kStaleContacts, mission::FailsafeTrigger::kLostShore}) {
    const mission::Failsafe* a = monitor_.Active(trigger);
    if (!f && a && a->action != mission::FailsafeAction::kContinue) f = a;
  }
  if (f && f->action == mission::FailsafeAction::kHalt) halted = true;
  const bool want_phase = f && f->action == mission::FailsafeAction::kPhase;
  if (want_phase && !failsafe_phase_) {
    failsafe_phase_ = mission_->EnterFailsafePhase(f->phase, situation, d);
    failsafe_resume_ = f->resume;
  } else if (!want_phase && failsafe_phase_) {
    failsafe_phase_ = false;
    mission_->LeaveFailsafePhase(failsafe_resume_, d);
  }
}

void BoatNode::Answer() {
  const msgs::VehicleState s = *pending_;
  pending_.reset();
  const double t_s = static_cast<double>(s.stamp_ns) * 1e-9;
  const Eigen::Vector2d position(s.x_m, s.y_m);

  mission::Situation situation;
  situation.t_s = t_s;
  situation.position = position;
  situation.velocity = {s.vx_mps, s.vy_mps};
  // Operator commands are for the mission: a boat that is not running it (stopped, homing) keeps
  // them until it does, rather than losing what it acknowledged.
  if (mode_ == msgs::BoatMode::kAuto && mission_) {
    situation.operator_commands = std::move(operator_commands_);
    operator_commands_.clear();
  }
  ContactPicture picture =
      PictureContacts(config_.id, pending_fleet_, contact_lists_.At(s.step), s.stamp_ns, config_.contacts);
  situation.contacts = std::move(picture.views);
  situation.dead_end = dead_ends_.current();
  if (picture.too_old != reported_too_old_) {
    service::Log(who_, "t=" + Seconds(t_s) + " s: " + std::to_string(picture.too_old) +
                           " contact report(s) older than " + Seconds(config_.contacts.max_age_s) + " s left out");
    reported_too_old_ = picture.too_old;
  }
  if (!warned_late_ && clock_.Now() - pending_since_ >= config_.wait_for_step) {
    service::Log(who_, "step " + std::to_string(s.step) + ": answered without every contact list of the step "
                       "after waiting " + std::to_string(config_.wait_for_step.count()) + " ms (reported once)");
    warned_late_ = true;
  }
  CheckFailsafes(s.stamp_ns);

  // Step 2: high-level control.
  const field::Field* field = nullptr;
  bool stop_motor = false;
  bool failsafe_halt = false;
  if (mode_ == msgs::BoatMode::kAuto && mission_) {
    mission::Decision d = mission_->Step(situation);
    ApplyFailsafes(situation, d, failsafe_halt);
    field = d.field;
    stop_motor = d.stop_motor;
    if (d.phase_changed) {
      dead_ends_.Forget();
      service::Log(who_, "t=" + Seconds(t_s) + " s: phase '" + d.phase + "'");
      PublishEvent(msgs::EventKind::kPhaseChange, s.stamp_ns, d.phase, mission_->mission().name, s.x_m, s.y_m);
      status_dirty_ = true;
    }
    for (const auto& note : d.notes) service::Log(who_, note);
    if (status_.phase != d.phase) status_dirty_ = true;
    status_.phase = d.phase;
    const mission::ResumePoint here = mission_->resume_point();
    if (here.phase_index != status_.phase_index || here.bound != status_.bound ||
        here.motor_stopped != status_.motor_stopped) {
      status_dirty_ = true;
    }
    status_.phase_index = here.phase_index;
    status_.phase_since_ns = here.phase_since_ns;
    status_.bound = here.bound;
    status_.motor_stopped = here.motor_stopped;
  } else if (mode_ == msgs::BoatMode::kHome && home_field_) {
    field = &*home_field_;
  }
  const bool idle = field == nullptr;

  // Step 3: the field at the boat, live nodes reading the contacts and the wind.
  const field::EvalContext ctx = LiveContext(picture, s, wind_);
  const field::Vec2 v = idle ? field::Vec2::Zero() : field->Evaluate(position, ctx);
  // The helm takes a vector that is not finite for no direction (docs/conventions.md): said once
  // a phase, since the boat then holds its heading with no way on and the log must say why.
  if (!v.allFinite() && overflow_logged_phase_ != status_.phase) {
    overflow_logged_phase_ = status_.phase;
    std::ostringstream what;
    what << "t=" << Seconds(t_s) << " s: the field of phase '" << status_.phase << "' is not finite at ("
         << position.x() << ", " << position.y() << ") (" << v.x() << " " << v.y()
         << "): its parameters overflow the range of doubles there; no direction to steer by";
    service::Log(who_, what.str());
  }

  // Step 4: low-level control.
  const vehicle::HullState hull = msgs::HullStateOf(s);
  const bool halted = idle || stop_motor || failsafe_halt || mode_ == msgs::BoatMode::kStopped ||
                      mode_ == msgs::BoatMode::kAborted;
  const vehicle::Wind wind{wind_ ? wind_->from_rad : 0.0, wind_ ? wind_->speed_mps : 0.0};
  const vehicle::HelmOutput out = halted ? helm_->Halt(hull) : helm_->Steer(v, hull, wind, t_s);
  WatchDeadEnds(s, situation, ctx, v, !halted);
  const double desired = out.desired_heading_rad;
  msgs::ActuatorCommand cmd = msgs::CommandOf(config_.id, s.stamp_ns, s.step, out.actuation);
  msgs::EchoState(s, cmd);
  cmd.has_intent = config_.share_intent;
  cmd.intent_vx_mps = out.intended_velocity.x();
  cmd.intent_vy_mps = out.intended_velocity.y();
  if (Result<bool> sent = command_out_->Write(cmd); !sent) service::Log(who_, "command not sent: " + ToString(sent.errors()));
  last_answer_ = cmd;

  // Status: on change, and every status_period_s.
  status_.desired_heading_rad = desired;
  status_.field_x = v.x();
  status_.field_y = v.y();
  double nearest = std::numeric_limits<double>::infinity();
  std::string nearest_id;
  for (const auto& c : situation.contacts) {
    const double d = (c.position - position).norm();
    if (d < nearest) {
      nearest = d;
      nearest_id = c.id;
    }
  }
  status_.nearest_contact = nearest_id;
  status_.nearest_contact_m = nearest_id.empty() ? -1.0 : nearest;
  const msgs::BoatMode reported =
      (stop_motor || failsafe_halt) && mode_ == msgs::BoatMode::kAuto ? msgs::BoatMode::kStopped : mode_;
  if (reported != reported_mode_) status_dirty_ = true;
  reported_mode_ = reported;
  if (status_dirty_ || s.stamp_ns >= last_status_ns_ + static_cast<std::uint64_t>(config_.status_period_s * 1e9)) {
    PublishStatus(s.stamp_ns);
  }
}

// The dead-end detector sees what the boat steered by this step; a mission's dead_end
// condition reads its verdict at the next one.
void BoatNode::WatchDeadEnds(const msgs::VehicleState& s, const mission::Situation& situation,
                             const field::EvalContext& ctx, const field::Vec2& v, bool steering) {
  mission::DeadEndInput in;
  in.t_s = situation.t_s;
  in.position = situation.position;
  in.velocity = situation.velocity;
  in.heading_rad = s.heading_rad;
  in.field = v;
  in.steering = steering;
  in.sailboat = s.kind == vehicle::VesselKind::kSailboat;
  in.has_wind = ctx.has_wind;
  in.wind_from_rad = ctx.wind_from_rad;
  in.wind_speed_mps = wind_ ? wind_->speed_mps : 0.0;
  in.own_radius_m = s.length_m / 2;
  in.contacts = ctx.contacts;  // PictureContacts builds the views and the live contacts in one order
  in.contact_count = std::min(ctx.contact_count, situation.contacts.size());
  in.contact_name = [&situation](std::size_t i) { return situation.contacts[i].id; };
  const mission::DeadEndDetector::Result r = dead_ends_.Update(in);
  if (!r.changed) return;
  const std::string name(mission::DeadEndName(r.now.kind));
  if (r.now.kind == mission::DeadEndKind::kNone) {
    service::Log(who_, "t=" + Seconds(in.t_s) + " s: out of the dead end '" + status_.dead_end + "'");
  } else {
    const std::string detail = r.now.detail + (r.now.kind == mission::DeadEndKind::kUnavoidable
                                                   ? ": a collision can no longer be avoided" : "");
    service::Log(who_, "t=" + Seconds(in.t_s) + " s: DEAD END '" + name + "': " + detail);
    PublishEvent(msgs::EventKind::kDeadEnd, s.stamp_ns, name, detail, s.x_m, s.y_m);
  }
  status_.dead_end = name;
  status_dirty_ = true;
}

void BoatNode::PublishStatus(std::uint64_t stamp_ns) {
  status_.stamp_ns = stamp_ns;
  status_.mission_revision = active_revision();
  status_.mode = reported_mode_;
  if (Result<bool> sent = status_out_->Write(status_); !sent) service::Log(who_, "status not sent: " + ToString(sent.errors()));
  last_status_ns_ = stamp_ns;
  status_dirty_ = false;
}

void BoatNode::PublishEvent(msgs::EventKind kind, std::uint64_t stamp_ns, const std::string& other,
                            const std::string& detail, double x, double y) {
  msgs::Event e;
  e.stamp_ns = stamp_ns;
  e.kind = kind;
  e.source = config_.id;
  e.subject = config_.id;
  e.other = other.substr(0, msgs::kMaxNameLength);
  e.detail = detail.substr(0, msgs::kMaxTextLength);
  e.x_m = x;
  e.y_m = y;
  (void)events_out_->Write(e);
}

}  // namespace vfleet::boat
