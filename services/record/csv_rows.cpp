#include "services/record/csv_rows.hpp"

#include <cmath>
#include <cstdio>

#include "common/core/angles.hpp"
#include "common/msgs/names.hpp"
#include "common/vehicle/vessel_kind.hpp"

namespace vfleet::record {
namespace {

// Free text as one CSV field (RFC 4180: quoted when it holds a comma, a quote or a line break).
std::string Text(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string Deg(double rad) { return Num(RadToDeg(rad)); }
std::string Sec(std::uint64_t ns) { return Num(static_cast<double>(ns) * 1e-9); }

}  // namespace

const char* Csv<msgs::VehicleState>::Header() {
  return "t_s,step,vehicle,kind,x_m,y_m,heading_deg,surge_mps,sway_mps,yaw_rate_degps,vx_mps,vy_mps,length_m";
}
void Csv<msgs::VehicleState>::Rows(const msgs::VehicleState& s, std::ostream& out) {
  out << Sec(s.stamp_ns) << ',' << s.step << ',' << s.vehicle_id << ',' << vehicle::KindName(s.kind) << ',' << Num(s.x_m)
      << ',' << Num(s.y_m) << ',' << Deg(s.heading_rad) << ',' << Num(s.surge_mps) << ',' << Num(s.sway_mps) << ','
      << Deg(s.yaw_rate_radps) << ',' << Num(s.vx_mps) << ',' << Num(s.vy_mps) << ',' << Num(s.length_m) << '\n';
}

// A fleet state is every boat's state of one step: the vehicle states' rows.
const char* Csv<msgs::FleetState>::Header() { return Csv<msgs::VehicleState>::Header(); }
void Csv<msgs::FleetState>::Rows(const msgs::FleetState& f, std::ostream& out) {
  for (const auto& s : f.states) Csv<msgs::VehicleState>::Rows(s, out);
}

const char* Csv<msgs::ActuatorCommand>::Header() {
  return "t_s,step,vehicle,rudder_deg,sheet_deg,thrust_n,steering_deg,motor_on,answered_x_m,answered_y_m,"
         "answered_heading_deg,intent_vx_mps,intent_vy_mps";
}
void Csv<msgs::ActuatorCommand>::Rows(const msgs::ActuatorCommand& c, std::ostream& out) {
  out << Sec(c.stamp_ns) << ',' << c.step << ',' << c.vehicle_id << ',' << Deg(c.rudder_rad) << ',' << Deg(c.sheet_rad)
      << ',' << Num(c.thrust_n) << ',' << Deg(c.steering_rad) << ',' << (c.motor_on ? 1 : 0) << ','
      << Num(c.answered_x_m) << ',' << Num(c.answered_y_m) << ',' << Deg(c.answered_heading_rad) << ',';
  // No intent (a boat run with --no-intent): both left empty.
  if (c.has_intent) out << Num(c.intent_vx_mps) << ',' << Num(c.intent_vy_mps);
  else out << ',';
  out << '\n';
}

const char* Csv<msgs::SimClock>::Header() { return "t_s,step,period_s,mode,finished"; }
void Csv<msgs::SimClock>::Rows(const msgs::SimClock& c, std::ostream& out) {
  static const char* const kModes[] = {"real_time", "scaled", "lock_step"};
  out << Sec(c.stamp_ns) << ',' << c.step << ',' << Sec(c.period_ns) << ',' << kModes[static_cast<int>(c.mode) % 3] << ','
      << (c.finished ? 1 : 0) << '\n';
}

const char* Csv<msgs::Wind>::Header() { return "t_s,from_deg,speed_mps"; }
void Csv<msgs::Wind>::Rows(const msgs::Wind& w, std::ostream& out) {
  out << Sec(w.stamp_ns) << ',' << Deg(w.from_rad) << ',' << Num(w.speed_mps) << '\n';
}

const char* Csv<msgs::ContactList>::Header() {
  return "t_s,step,source_id,page,pages,contact,kind,name,x_m,y_m,course_deg,speed_mps,radius_m,seen_s,stale,recipient";
}
void Csv<msgs::ContactList>::Rows(const msgs::ContactList& l, std::ostream& out) {
  for (const auto& c : l.contacts) {
    out << Sec(l.stamp_ns) << ',' << l.step << ',' << l.source_id << ',' << l.page << ',' << l.pages << ','
        << Text(c.contact_id) << ',' << msgs::SourceName(c.source) << ',' << Text(c.name) << ',' << Num(c.x_m) << ','
        << Num(c.y_m) << ',' << Deg(c.course_rad) << ',' << Num(c.speed_mps) << ',' << Num(c.radius_m) << ','
        << Sec(c.seen_ns) << ',' << (c.stale ? 1 : 0) << ',' << Text(l.recipient_id) << '\n';
  }
}

const char* Csv<msgs::Mission>::Header() { return "vehicle,revision,name,phases,failsafes,resume_valid,resume_phase"; }
void Csv<msgs::Mission>::Rows(const msgs::Mission& m, std::ostream& out) {
  out << m.vehicle_id << ',' << m.revision << ',' << Text(m.spec.name) << ',' << m.spec.phases.size() << ','
      << m.spec.failsafes.size() << ',' << (m.resume.valid ? 1 : 0) << ',' << m.resume.phase_index << '\n';
}

const char* Csv<msgs::BoatStatus>::Header() {
  return "t_s,vehicle,mode,mission,revision,phase,phase_since_s,desired_heading_deg,field_x,field_y,nearest_contact,"
         "nearest_contact_m,rejected_revision,rejection,failsafe,command_sequence,dead_end";
}
void Csv<msgs::BoatStatus>::Rows(const msgs::BoatStatus& s, std::ostream& out) {
  out << Sec(s.stamp_ns) << ',' << s.vehicle_id << ',' << msgs::ModeName(s.mode) << ',' << Text(s.mission_name) << ','
      << s.mission_revision << ',' << Text(s.phase) << ',' << Sec(s.phase_since_ns) << ',' << Deg(s.desired_heading_rad)
      << ',' << Num(s.field_x) << ',' << Num(s.field_y) << ',' << Text(s.nearest_contact) << ','
      << Num(s.nearest_contact_m) << ',' << s.rejected_revision << ',' << Text(s.rejection) << ',' << Text(s.failsafe)
      << ',' << s.command_sequence << ',' << Text(s.dead_end) << '\n';
}

const char* Csv<msgs::FleetCommand>::Header() { return "target,sequence,kind,argument"; }
void Csv<msgs::FleetCommand>::Rows(const msgs::FleetCommand& c, std::ostream& out) {
  out << c.target << ',' << c.sequence << ',' << msgs::CommandName(c.kind) << ',' << Text(c.argument) << '\n';
}

const char* Csv<msgs::Heartbeat>::Header() { return "source,sequence,wall_s"; }
void Csv<msgs::Heartbeat>::Rows(const msgs::Heartbeat& h, std::ostream& out) {
  out << h.source << ',' << h.sequence << ',' << Sec(h.wall_ns) << '\n';
}

const char* Csv<msgs::Event>::Header() { return "t_s,kind,source,subject,other,detail,x_m,y_m"; }
void Csv<msgs::Event>::Rows(const msgs::Event& e, std::ostream& out) {
  out << Sec(e.stamp_ns) << ',' << msgs::EventName(e.kind) << ',' << Text(e.source) << ',' << Text(e.subject) << ','
      << Text(e.other) << ',' << Text(e.detail) << ',' << Num(e.x_m) << ',' << Num(e.y_m) << '\n';
}

}  // namespace vfleet::record
