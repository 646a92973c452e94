#include "tests/support/sample_messages.hpp"

#include <tuple>

#include "common/field/kinds.hpp"

namespace vfleet::transport::test {
namespace {

auto Tie(const msgs::Contact& c) {
  return std::tie(c.contact_id, c.source, c.name, c.x_m, c.y_m, c.course_rad, c.speed_mps, c.radius_m,
                  c.seen_ns, c.stale);
}
// A node as the wire carries it: its kind's index, both parameter slots, its children.
auto Tie(const field::SpecNode& n) {
  return std::make_tuple(n.params.index(), field::GetParam(n.params, 0), field::GetParam(n.params, 1), n.children);
}
auto Tie(const mission::Point2& p) { return std::tie(p.x, p.y); }
auto Tie(const mission::Transition& t) {
  return std::tie(t.condition, t.x, t.y, t.radius_m, t.distance_m, t.seconds, t.contact_id, t.command,
                  t.target_phase, t.stop_motor);
}
auto Tie(const mission::Failsafe& f) { return std::tie(f.trigger, f.after_s, f.action, f.phase, f.resume); }
auto Tie(const mission::Binding& b) {
  return std::tie(b.name, b.kind, b.contact_id, b.offset_deg, b.node, b.param);
}

bool Same(const msgs::Contact& a, const msgs::Contact& b);
bool Same(const field::SpecNode& a, const field::SpecNode& b);
bool Same(const mission::Point2& a, const mission::Point2& b);
bool Same(const mission::Transition& a, const mission::Transition& b);
bool Same(const mission::Binding& a, const mission::Binding& b);
bool Same(const mission::Failsafe& a, const mission::Failsafe& b);
bool Same(const mission::PhaseSpec& a, const mission::PhaseSpec& b);

template <typename T>
bool SameElements(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!Same(a[i], b[i])) return false;
  }
  return true;
}

bool Same(const msgs::Contact& a, const msgs::Contact& b) { return Tie(a) == Tie(b); }
bool Same(const field::SpecNode& a, const field::SpecNode& b) { return Tie(a) == Tie(b); }
bool Same(const mission::Point2& a, const mission::Point2& b) { return Tie(a) == Tie(b); }
bool Same(const mission::Transition& a, const mission::Transition& b) {
  return Tie(a) == Tie(b) && SameElements(a.polygon, b.polygon);
}
bool Same(const mission::Binding& a, const mission::Binding& b) { return Tie(a) == Tie(b); }
bool Same(const mission::Failsafe& a, const mission::Failsafe& b) { return Tie(a) == Tie(b); }
bool Same(const mission::PhaseSpec& a, const mission::PhaseSpec& b) {
  return a.name == b.name && a.stop_motor == b.stop_motor && SameElements(a.field.nodes, b.field.nodes) &&
         SameElements(a.transitions, b.transitions) && SameElements(a.bindings, b.bindings);
}

}  // namespace

msgs::VehicleState SampleVehicleState() {
  msgs::VehicleState s;
  s.vehicle_id = "boat-07";
  s.stamp_ns = 123'456'789'012ULL;
  s.step = 4242;
  s.fleet_count = 31;
  s.kind = vehicle::VesselKind::kSailboat;
  s.x_m = -12.5;
  s.y_m = 1e6 + 0.125;
  s.heading_rad = 2.9;
  s.surge_mps = 1.75;
  s.sway_mps = -0.03;
  s.yaw_rate_radps = 0.01;
  s.vx_mps = -1.5;
  s.vy_mps = 0.5;
  s.length_m = 4.2;
  s.has_intent = true;
  s.intent_vx_mps = -1.25;
  s.intent_vy_mps = 0.75;
  return s;
}

msgs::ActuatorCommand SampleActuatorCommand() {
  msgs::ActuatorCommand c;
  c.vehicle_id = "boat-07";
  c.stamp_ns = 123'456'789'013ULL;
  c.step = 4242;
  c.rudder_rad = -0.3;
  c.sheet_rad = 0.7;
  c.thrust_n = 120.5;
  c.steering_rad = 0.2;
  c.motor_on = false;
  c.answered_x_m = -12.5;
  c.answered_y_m = 1e6 + 0.125;
  c.answered_heading_rad = 2.9;
  c.answered_surge_mps = 1.75;
  c.answered_sway_mps = -0.03;
  c.answered_yaw_rate_radps = 0.01;
  c.has_intent = true;
  c.intent_vx_mps = 0.5;
  c.intent_vy_mps = -1.125;
  return c;
}

msgs::Wind SampleWind() { return msgs::Wind{99, -2.5, 7.25}; }

msgs::SimClock SampleSimClock() {
  msgs::SimClock c;
  c.stamp_ns = 5'000'000'000ULL;
  c.step = 50;
  c.period_ns = 50'000'000;
  c.mode = msgs::ClockMode::kScaled;
  c.finished = true;
  return c;
}

msgs::ContactList SampleContactList() {
  msgs::ContactList l;
  l.source_id = "ais-1";
  l.stamp_ns = 77;
  l.step = 8;
  for (int i = 0; i < 5; ++i) {
    msgs::Contact c;
    c.contact_id = i == 0 ? "227006760" : "buoy-" + std::to_string(i);
    c.source = i == 0 ? msgs::ContactSource::kAis
                      : (i == 1 ? msgs::ContactSource::kFleet : msgs::ContactSource::kScripted);
    c.name = i == 0 ? "MARIE GALANTE" : "";
    c.x_m = 10.0 * i;
    c.y_m = -3.0 * i;
    c.course_rad = 0.1 * i;
    c.speed_mps = 2.0 + i;
    c.radius_m = 1.5;
    c.seen_ns = 1000 + i;
    c.stale = i % 2 == 1;
    l.contacts.push_back(c);
  }
  l.page = 1;
  l.pages = 3;
  l.overflow = 17;
  l.recipient_id = "m1";
  l.range_m = 250.5;
  return l;
}

msgs::Mission SampleMission() {
  msgs::Mission m;
  m.vehicle_id = "boat-07";
  m.revision = 3;
  m.spec.name = "survey north";
  for (int p = 0; p < 4; ++p) {
    mission::PhaseSpec phase;
    phase.name = "phase-" + std::to_string(p);
    phase.stop_motor = p == 3;
    // Node i has children i+1 and i+2 where they exist: a valid-looking flat table, every kind
    // with distinct parameters where it has them.
    const int nodes = 600;
    for (int i = 0; i < nodes; ++i) {
      field::SpecNode n{*field::NodeParamsForIndex(static_cast<std::size_t>(i) % field::kKindCount), {}};
      field::SetParam(n.params, 0, 0.5 * i);
      field::SetParam(n.params, 1, -1.0 / (i + 1));
      for (int c = i + 1; c <= i + 2 && c < nodes; ++c) n.children.push_back(static_cast<std::uint32_t>(c));
      phase.field.nodes.push_back(n);
    }
    mission::Transition t;
    t.condition = mission::ConditionKind::kContactInPolygon;
    t.x = 1;
    t.y = 2;
    t.radius_m = 3;
    t.distance_m = 4;
    t.seconds = 5;
    t.polygon = {{0, 0}, {100, 0}, {100, 50}, {0, 50}};
    t.contact_id = "227006760";
    t.command = "resume";
    t.target_phase = "phase-" + std::to_string((p + 1) % 4);
    t.stop_motor = true;
    phase.transitions.push_back(t);
    mission::Transition timeout;
    timeout.condition = mission::ConditionKind::kTimeInPhase;
    timeout.seconds = 600;
    phase.transitions.push_back(timeout);
    phase.bindings.push_back({"ship_course", mission::BindingKind::kContactCourseDeg, "227006760", 90, 3, 0});
    phase.bindings.push_back({"ship_bearing", mission::BindingKind::kBearingToContactDeg, "buoy-2", -15, 7, 1});
    phase.bindings.push_back({"buoy_x", mission::BindingKind::kContactX, "buoy-2", 2.5, 599, 0});
    phase.bindings.push_back({"buoy_y", mission::BindingKind::kContactY, "buoy-2", -2.5, 599, 1});
    m.spec.phases.push_back(phase);
  }
  m.spec.failsafes.push_back({mission::FailsafeTrigger::kLostShore, 30, mission::FailsafeAction::kPhase, "phase-2", true});
  m.spec.failsafes.push_back({mission::FailsafeTrigger::kStaleContacts, 7.5, mission::FailsafeAction::kHalt, "", false});
  m.spec.failsafes.push_back({mission::FailsafeTrigger::kStaleState, 2, mission::FailsafeAction::kHalt, "", true});
  m.resume = {true, 2, 123'000'000'000ULL, {90.5, -15.25}, true};
  return m;
}

msgs::BoatStatus SampleBoatStatus() {
  msgs::BoatStatus s;
  s.vehicle_id = "boat-07";
  s.stamp_ns = 31;
  s.mission_revision = 3;
  s.mission_name = "survey north";
  s.phase = "phase-1";
  s.mode = msgs::BoatMode::kHome;
  s.desired_heading_rad = -1.25;
  s.field_x = 0.5;
  s.field_y = -0.25;
  s.nearest_contact = "227006760";
  s.nearest_contact_m = 42.5;
  s.rejected_revision = 2;
  s.rejection = std::string(200, 'r') + ": add[1].rotate.of: unknown field 'repel_pont'";
  s.instance = 0x0123456789abcdefULL;
  s.id_claimed = true;
  s.mission_digest = 0xfedcba9876543210ULL;
  s.phase_index = 1;
  s.phase_since_ns = 29;
  s.bound = {1.5, -2.5, 1e300};
  s.motor_stopped = true;
  s.failsafe = "stale_contacts";
  s.failsafe_since_ns = 30;
  s.command_sequence = 0x8000000000000001ULL;
  s.dead_end = "in_irons";
  return s;
}

msgs::FleetCommand SampleFleetCommand() {
  msgs::FleetCommand c;
  c.target = "*";
  c.sequence = 0x7000000000000011ULL;  // beyond 32 bits
  c.kind = msgs::FleetCommandKind::kOperator;
  c.argument = "resume";
  return c;
}

msgs::Heartbeat SampleHeartbeat() {
  msgs::Heartbeat h;
  h.source = "shore";
  h.sequence = 4'000'000'001ULL;
  h.wall_ns = 1'765'000'000'123'456'789ULL;
  return h;
}

msgs::Event SampleEvent() {
  msgs::Event e;
  e.stamp_ns = 64;
  e.kind = msgs::EventKind::kCollision;
  e.source = "physics";
  e.subject = "boat-07";
  e.other = "227006760";
  e.detail = "hulls overlap by 0.4 m";
  e.x_m = 3.5;
  e.y_m = -7.25;
  return e;
}

bool Same(const msgs::VehicleState& a, const msgs::VehicleState& b) {
  return std::tie(a.vehicle_id, a.stamp_ns, a.step, a.fleet_count, a.kind, a.x_m, a.y_m, a.heading_rad,
                  a.surge_mps, a.sway_mps, a.yaw_rate_radps, a.vx_mps, a.vy_mps, a.length_m,
                  a.has_intent, a.intent_vx_mps, a.intent_vy_mps) ==
         std::tie(b.vehicle_id, b.stamp_ns, b.step, b.fleet_count, b.kind, b.x_m, b.y_m, b.heading_rad,
                  b.surge_mps, b.sway_mps, b.yaw_rate_radps, b.vx_mps, b.vy_mps, b.length_m,
                  b.has_intent, b.intent_vx_mps, b.intent_vy_mps);
}

bool Same(const msgs::ActuatorCommand& a, const msgs::ActuatorCommand& b) {
  return std::tie(a.vehicle_id, a.stamp_ns, a.step, a.rudder_rad, a.sheet_rad, a.thrust_n, a.steering_rad,
                  a.motor_on, a.answered_x_m, a.answered_y_m, a.answered_heading_rad, a.answered_surge_mps,
                  a.answered_sway_mps, a.answered_yaw_rate_radps, a.has_intent, a.intent_vx_mps, a.intent_vy_mps) ==
         std::tie(b.vehicle_id, b.stamp_ns, b.step, b.rudder_rad, b.sheet_rad, b.thrust_n, b.steering_rad,
                  b.motor_on, b.answered_x_m, b.answered_y_m, b.answered_heading_rad, b.answered_surge_mps,
                  b.answered_sway_mps, b.answered_yaw_rate_radps, b.has_intent, b.intent_vx_mps, b.intent_vy_mps);
}

bool Same(const msgs::Wind& a, const msgs::Wind& b) {
  return std::tie(a.stamp_ns, a.from_rad, a.speed_mps) == std::tie(b.stamp_ns, b.from_rad, b.speed_mps);
}

bool Same(const msgs::SimClock& a, const msgs::SimClock& b) {
  return std::tie(a.stamp_ns, a.step, a.period_ns, a.mode, a.finished) ==
         std::tie(b.stamp_ns, b.step, b.period_ns, b.mode, b.finished);
}

bool Same(const msgs::ContactList& a, const msgs::ContactList& b) {
  return std::tie(a.source_id, a.stamp_ns, a.step, a.page, a.pages, a.overflow, a.recipient_id, a.range_m) ==
             std::tie(b.source_id, b.stamp_ns, b.step, b.page, b.pages, b.overflow, b.recipient_id, b.range_m) &&
         SameElements(a.contacts, b.contacts);
}

bool Same(const msgs::Mission& a, const msgs::Mission& b) {
  return std::tie(a.vehicle_id, a.revision, a.spec.name) == std::tie(b.vehicle_id, b.revision, b.spec.name) &&
         SameElements(a.spec.phases, b.spec.phases) && SameElements(a.spec.failsafes, b.spec.failsafes) &&
         std::tie(a.resume.valid, a.resume.phase_index, a.resume.phase_since_ns, a.resume.bound, a.resume.motor_stopped) ==
             std::tie(b.resume.valid, b.resume.phase_index, b.resume.phase_since_ns, b.resume.bound, b.resume.motor_stopped);
}

msgs::FleetState SampleFleetState(std::size_t boats) {
  msgs::FleetState fleet;
  fleet.stamp_ns = 123'456'789'012ULL;
  fleet.step = 4242;
  for (std::size_t i = 0; i < boats; ++i) {
    msgs::VehicleState state = SampleVehicleState();
    state.vehicle_id = "boat-" + std::to_string(i);
    state.kind = i % 2 == 0 ? vehicle::VesselKind::kSailboat : vehicle::VesselKind::kMotorboat;
    state.x_m = 10.0 * static_cast<double>(i);
    fleet.states.push_back(state);
  }
  fleet.contact_sources = {{"ais", 4243}, {"obstacles", 4242}};
  fleet.has_wind = true;
  fleet.wind_stamp_ns = 123'000'000'000ULL;
  return fleet;
}

bool Same(const msgs::FleetState& a, const msgs::FleetState& b) {
  if (a.stamp_ns != b.stamp_ns || a.step != b.step || a.has_wind != b.has_wind || a.wind_stamp_ns != b.wind_stamp_ns ||
      a.states.size() != b.states.size() ||
      a.contact_sources.size() != b.contact_sources.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    if (!Same(a.states[i], b.states[i])) return false;
  }
  for (std::size_t i = 0; i < a.contact_sources.size(); ++i) {
    if (a.contact_sources[i].source_id != b.contact_sources[i].source_id ||
        a.contact_sources[i].step != b.contact_sources[i].step) {
      return false;
    }
  }
  return true;
}

bool Same(const msgs::BoatStatus& a, const msgs::BoatStatus& b) {
  return std::tie(a.vehicle_id, a.stamp_ns, a.mission_revision, a.mission_name, a.phase, a.mode,
                  a.desired_heading_rad, a.field_x, a.field_y, a.nearest_contact, a.nearest_contact_m,
                  a.rejected_revision, a.rejection, a.instance, a.id_claimed, a.mission_digest, a.phase_index, a.phase_since_ns,
                  a.bound, a.motor_stopped, a.failsafe, a.failsafe_since_ns, a.command_sequence, a.dead_end) ==
         std::tie(b.vehicle_id, b.stamp_ns, b.mission_revision, b.mission_name, b.phase, b.mode,
                  b.desired_heading_rad, b.field_x, b.field_y, b.nearest_contact, b.nearest_contact_m,
                  b.rejected_revision, b.rejection, b.instance, b.id_claimed, b.mission_digest, b.phase_index, b.phase_since_ns,
                  b.bound, b.motor_stopped, b.failsafe, b.failsafe_since_ns, b.command_sequence, b.dead_end);
}

bool Same(const msgs::FleetCommand& a, const msgs::FleetCommand& b) {
  return std::tie(a.target, a.sequence, a.kind, a.argument) ==
         std::tie(b.target, b.sequence, b.kind, b.argument);
}

bool Same(const msgs::Heartbeat& a, const msgs::Heartbeat& b) {
  return std::tie(a.source, a.sequence, a.wall_ns) == std::tie(b.source, b.sequence, b.wall_ns);
}

bool Same(const msgs::Event& a, const msgs::Event& b) {
  return std::tie(a.stamp_ns, a.kind, a.source, a.subject, a.other, a.detail, a.x_m, a.y_m) ==
         std::tie(b.stamp_ns, b.kind, b.source, b.subject, b.other, b.detail, b.x_m, b.y_m);
}

}  // namespace vfleet::transport::test
