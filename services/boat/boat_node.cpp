#include "services/boat/boat_node.hpp"

#include <cmath>
#include <limits>

#include "common/core/angles.hpp"
#include "common/msgs/vessel_messages.hpp"
#include "services/common/service_support.hpp"

namespace vfleet::boat {
namespace {

// Return home: a long-range attractive point at the boat's start, enlarged k times, and the
// contacts kept away: {add: [{shift: {x, y, of: {scale: {k, of: attract_point_long}}}},
// {repel_contacts: {k: 30, range_m: 60}}]}.
field::Field HomeField(const Eigen::Vector2d& home, double k) {
  field::FieldSpec spec;
  spec.nodes = {{field::Add{}, {1, 4}},
                {field::Shift{home.x(), home.y()}, {2}},
                {field::Scale{k}, {3}},
                {field::AttractPointLong{}, {}},
                {field::RepelContacts{30, 60}, {}}};
  return field::Compile(spec).value();
}

}  // namespace

BoatNode::BoatNode(BoatConfig config, transport::Bus& bus, Clock& clock)
    : config_(std::move(config)),
      who_("vfleet-boat " + config_.id),
      bus_(bus),
      clock_(clock),
      fleet_in_(transport::MakeReader(bus, transport::kFleetStateTopic)),
      wind_in_(transport::MakeReader(bus, transport::kWindTopic)),
      contacts_in_(transport::MakeReader(bus, transport::kContactListTopic)),
      missions_in_(transport::MakeReader(bus, transport::kMissionTopic)),
      commands_in_(transport::MakeReader(bus, transport::kFleetCommandTopic)),
      run_in_(transport::MakeReader(bus, transport::kRunStateTopic)),
      command_out_(transport::MakeWriter(bus, transport::kActuatorCommandTopic)),
      status_out_(transport::MakeWriter(bus, transport::kBoatStatusTopic)),
      events_out_(transport::MakeWriter(bus, transport::kEventTopic)),
      helm_(vehicle::MakeHelm(vehicle::DefaultBoatSetup(config_.kind))) {
  status_.vehicle_id = config_.id;
  PublishStatus(0);  // "here, no mission yet": the shore and physics see the boat is up
}

bool BoatNode::Spin(std::chrono::nanoseconds max_wait) {
  Receive();
  if (pending_ && StepReady()) Answer();
  if (status_dirty_) PublishStatus(pending_ ? pending_->stamp_ns : last_status_ns_);
  if (finished_) return false;
  // With a state pending, wake up soon to re-check the wait deadline.
  bus_.Wait(pending_ ? std::min<std::chrono::nanoseconds>(max_wait, std::chrono::milliseconds(5)) : max_wait);
  Receive();
  if (pending_ && StepReady()) Answer();
  return !finished_;
}

void BoatNode::Receive() {
  for (auto& c : run_in_->Take()) finished_ = finished_ || c.finished;
  for (auto& w : wind_in_->Take()) wind_ = w;
  for (auto& list : contacts_in_->Take()) contact_lists_.Add(std::move(list));
  for (auto& m : missions_in_->Take()) {
    if (m.vehicle_id == config_.id) OnMission(m);
  }
  for (auto& c : commands_in_->Take()) {
    if (c.target == config_.id || c.target == "*") OnCommand(c);
  }
  for (auto& fleet : fleet_in_->Take()) {
    for (const auto& s : fleet.states) {
      if (s.vehicle_id != config_.id) continue;
      if (!home_) {
        home_ = Eigen::Vector2d(s.x_m, s.y_m);
        home_field_ = HomeField(*home_, config_.home_attraction_k);
      }
      if (!pending_ || s.step > pending_->step) {
        pending_ = s;
        pending_fleet_ = fleet;
        pending_since_ = clock_.Now();
      }
    }
  }
}

void BoatNode::OnMission(const msgs::Mission& m) {
  if (m.revision <= active_revision() || m.revision == status_.rejected_revision) return;
  Result<mission::MissionController> controller = mission::MissionController::Create(m.spec);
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
    mode_ = msgs::BoatMode::kAuto;
    status_.mission_name = m.spec.name;
    service::Log(who_, "mission '" + m.spec.name + "' revision " + std::to_string(m.revision) + " accepted (" +
                           std::to_string(m.spec.phases.size()) + " phases)");
    PublishEvent(msgs::EventKind::kMissionAccepted, now, m.spec.name, "revision " + std::to_string(m.revision), 0, 0);
  }
  reported_mode_ = mode_;
  status_dirty_ = true;
}

void BoatNode::OnCommand(const msgs::FleetCommand& c) {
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
  // Every contact source heard of must have published this step's list.
  return contact_lists_.EveryoneHas(pending_->step);
}

void BoatNode::Answer() {
  const msgs::VehicleState s = *pending_;
  pending_.reset();
  const double t_s = static_cast<double>(s.stamp_ns) * 1e-9;
  const Eigen::Vector2d position(s.x_m, s.y_m);

  // Contacts: stale reports and the boat itself are left out.
  mission::Situation situation;
  situation.t_s = t_s;
  situation.position = position;
  situation.operator_commands = std::move(operator_commands_);
  operator_commands_.clear();
  // The fleet first, from the same step's FleetState, so that a boat's exact position wins over
  // its AIS report; then every broadcaster's list of this step.
  for (const auto& other : pending_fleet_.states) {
    if (other.vehicle_id == config_.id) continue;
    situation.contacts.push_back({other.vehicle_id, {other.x_m, other.y_m}, std::atan2(other.vy_mps, other.vx_mps),
                                  std::hypot(other.vx_mps, other.vy_mps)});
  }
  for (const msgs::ContactList* list : contact_lists_.At(s.step)) {
    for (const auto& c : list->contacts) {
      if (c.contact_id == config_.id || c.stale) continue;
      bool duplicate = false;
      for (const auto& known : situation.contacts) duplicate = duplicate || known.id == c.contact_id;
      if (!duplicate) situation.contacts.push_back({c.contact_id, {c.x_m, c.y_m}, c.course_rad, c.speed_mps});
    }
  }
  if (!warned_late_ && clock_.Now() - pending_since_ >= config_.wait_for_step) {
    service::Log(who_, "step " + std::to_string(s.step) + ": answered without every contact list of the step "
                       "after waiting " + std::to_string(config_.wait_for_step.count()) + " ms (reported once)");
    warned_late_ = true;
  }

  // Step 2: high-level control.
  const field::Field* field = nullptr;
  bool stop_motor = false;
  if (mode_ == msgs::BoatMode::kAuto && mission_) {
    mission::Decision d = mission_->Step(situation);
    field = d.field;
    stop_motor = d.stop_motor;
    if (d.phase_changed) {
      service::Log(who_, "t=" + std::to_string(t_s).substr(0, std::to_string(t_s).find('.') + 2) + " s: phase '" + d.phase + "'");
      PublishEvent(msgs::EventKind::kPhaseChange, s.stamp_ns, d.phase, mission_->mission().name, s.x_m, s.y_m);
      status_dirty_ = true;
    }
    for (const auto& note : d.notes) service::Log(who_, note);
    if (status_.phase != d.phase) status_dirty_ = true;
    status_.phase = d.phase;
  } else if (mode_ == msgs::BoatMode::kHome && home_field_) {
    field = &*home_field_;
  }
  const bool idle = field == nullptr;

  // Step 3: the field at the boat, live nodes reading the contacts and the wind.
  std::vector<field::LiveContact> live;
  live.reserve(situation.contacts.size());
  for (const auto& c : situation.contacts) live.push_back({c.position});
  field::EvalContext ctx;
  ctx.contacts = live.data();
  ctx.contact_count = live.size();
  if (wind_) {
    ctx.has_wind = true;
    ctx.wind_from_rad = wind_->from_rad;
  }
  const field::Vec2 v = idle ? field::Vec2::Zero() : field->Evaluate(position, ctx);

  // Step 4: low-level control.
  const vehicle::HullState hull = msgs::HullStateOf(s);
  const bool halted = idle || stop_motor || mode_ == msgs::BoatMode::kStopped || mode_ == msgs::BoatMode::kAborted;
  const vehicle::Wind wind{wind_ ? wind_->from_rad : 0.0, wind_ ? wind_->speed_mps : 0.0};
  const vehicle::HelmOutput out = halted ? helm_->Halt(hull) : helm_->Steer(v, hull, wind, t_s);
  const double desired = out.desired_heading_rad;
  const msgs::ActuatorCommand cmd = msgs::CommandOf(config_.id, s.stamp_ns, s.step, out.actuation);
  if (Result<bool> sent = command_out_->Write(cmd); !sent) service::Log(who_, "command not sent: " + ToString(sent.errors()));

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
  const msgs::BoatMode reported = stop_motor && mode_ == msgs::BoatMode::kAuto ? msgs::BoatMode::kStopped : mode_;
  if (reported != reported_mode_) status_dirty_ = true;
  reported_mode_ = reported;
  if (status_dirty_ || s.stamp_ns >= last_status_ns_ + static_cast<std::uint64_t>(config_.status_period_s * 1e9)) {
    PublishStatus(s.stamp_ns);
  }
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
