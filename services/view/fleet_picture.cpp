#include "services/view/fleet_picture.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/core/angles.hpp"
#include "common/field/yaml_codec.hpp"
#include "common/mission/controller.hpp"
#include "common/msgs/names.hpp"
#include "common/vehicle/vessel_kind.hpp"
#include "services/boat/contact_picture.hpp"

namespace vfleet::view {
namespace {

using nlohmann::json;

double Seconds(std::uint64_t ns) { return static_cast<double>(ns) * 1e-9; }
double Deg(double rad) { return RadToDeg(rad); }
// The fleet's numbers to a page ten times a second: millimetres, mm/s, hundredths of a degree,
// milliseconds are more than a chart shows, and a third of the bytes of full doubles.
double Milli(double v) { return std::round(v * 1000) / 1000; }
double CentiDeg(double rad) { return std::round(RadToDeg(rad) * 100) / 100; }
json Age(std::optional<Clock::TimePoint> at, Clock::TimePoint now) {
  if (!at) return nullptr;
  return Milli(std::chrono::duration<double>(now - *at).count());
}
json Point(double x, double y) { return json::array({x, y}); }
json Polygon(const std::vector<mission::Point2>& points) {
  json p = json::array();
  for (const auto& v : points) p.push_back(Point(v.x, v.y));
  return p;
}

// The no-go cone the tree projects onto: its first project / project_wind node.
json NoGo(const field::FieldSpec& spec, const std::optional<msgs::Wind>& wind) {
  for (const auto& node : spec.nodes) {
    if (const auto* p = std::get_if<field::Project>(&node.params)) {
      return {{"wind_from_deg", p->wind_from_deg}, {"half_angle_deg", p->half_angle_deg}};
    }
    if (const auto* p = std::get_if<field::ProjectWind>(&node.params); p && wind) {
      return {{"wind_from_deg", Deg(wind->from_rad)}, {"half_angle_deg", p->half_angle_deg}};
    }
  }
  return nullptr;
}

}  // namespace

FleetPicture::FleetPicture(std::string source, std::optional<scenario::Scenario> scenario)
    : source_(std::move(source)),
      scenario_(std::move(scenario)),
      epoch_ms_(static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                               std::chrono::system_clock::now().time_since_epoch())
                                               .count())) {}

void FleetPicture::OnFleetState(const msgs::FleetState& fleet, Clock::TimePoint now) {
  // A restarted physics sends its history again: never go back in time.
  if (fleet_ && fleet.stamp_ns < fleet_->stamp_ns) return;
  fleet_ = fleet;
  fleet_at_ = now;
  ++fleet_updates_;
}

void FleetPicture::OnStatus(const msgs::BoatStatus& status, Clock::TimePoint now) {
  const std::string id = status.vehicle_id;
  statuses_[id] = {status, now};
}

void FleetPicture::OnContacts(const msgs::ContactList& list, Clock::TimePoint now) {
  Listed& l = contacts_[list.source_id];
  if (list.step != l.step || list.stamp_ns != l.stamp_ns) {
    if (list.stamp_ns < l.stamp_ns) return;  // a late page of an older step
    l.filling.clear();
    l.step = list.step;
    l.stamp_ns = list.stamp_ns;
  }
  l.filling[list.page] = list;
  if (l.filling.size() >= list.pages) l.whole = l.filling;
  contacts_at_ = now;
}

void FleetPicture::OnWind(const msgs::Wind& wind) { wind_ = wind; }

void FleetPicture::OnMission(const msgs::Mission& mission) {
  auto& kept = missions_[mission.vehicle_id];
  kept[mission.revision] = mission;
  while (kept.size() > kKeptRevisions) kept.erase(kept.begin());
}

const msgs::Mission* FleetPicture::RunningMission(const std::string& boat) const {
  auto it = missions_.find(boat);
  if (it == missions_.end() || it->second.empty()) return nullptr;
  auto st = statuses_.find(boat);
  if (st == statuses_.end()) return &it->second.rbegin()->second;
  auto running = it->second.find(st->second.status.mission_revision);
  return running == it->second.end() ? nullptr : &running->second;
}

void FleetPicture::OnEvent(const msgs::Event& event) {
  events_.emplace_back(++events_total_, event);
  if (events_.size() > kKeptEvents) events_.pop_front();
}

void FleetPicture::OnRunState(const msgs::SimClock& clock) { finished_ = finished_ || clock.finished; }

void FleetPicture::OnShoreHeartbeat(Clock::TimePoint now) { shore_at_ = now; }

std::vector<const msgs::ContactList*> FleetPicture::LatestLists() const {
  std::vector<const msgs::ContactList*> lists;
  for (const auto& [source, listed] : contacts_) {
    for (const auto& [page, list] : listed.whole.empty() ? listed.filling : listed.whole) lists.push_back(&list);
  }
  return lists;
}

const msgs::VehicleState* FleetPicture::StateOf(const std::string& boat) const {
  if (!fleet_) return nullptr;
  for (const auto& s : fleet_->states) {
    if (s.vehicle_id == boat) return &s;
  }
  return nullptr;
}

json FleetPicture::Scenario() const {
  json j = {{"name", ""}, {"origin", nullptr}, {"extent", nullptr}, {"areas", json::array()}, {"boats", json::array()}};
  if (!scenario_) return j;
  const scenario::Scenario& s = *scenario_;
  j["name"] = s.name;
  j["origin"] = {{"lat_deg", s.origin.lat_deg}, {"lon_deg", s.origin.lon_deg}};
  if (s.plot_extent) j["extent"] = *s.plot_extent;
  for (const auto& c : s.checks) {
    if (!c.polygon.empty()) {
      json points = json::array();
      for (const auto& p : c.polygon) points.push_back(Point(p.x(), p.y()));
      j["areas"].push_back({{"name", c.name}, {"kind", "polygon"}, {"points", points}});
    } else if (c.kind == scenario::CheckKind::kRadialError) {
      j["areas"].push_back({{"name", c.name}, {"kind", "circle"}, {"center", Point(c.centre.x(), c.centre.y())},
                            {"radius_m", c.radius_m}});
    }
  }
  for (const auto& b : s.boats) j["boats"].push_back({{"id", b.id}, {"kind", std::string(vehicle::KindName(b.kind))}});
  return j;
}

json FleetPicture::Fleet(Clock::TimePoint now) const {
  json boats = json::array();
  std::vector<std::string> fleet_ids;
  if (fleet_) {
    for (const auto& s : fleet_->states) {
      fleet_ids.push_back(s.vehicle_id);
      json b = {{"id", s.vehicle_id},
                {"kind", std::string(vehicle::KindName(s.kind))},
                {"x_m", Milli(s.x_m)},
                {"y_m", Milli(s.y_m)},
                {"heading_deg", CentiDeg(s.heading_rad)},
                {"speed_mps", Milli(std::hypot(s.vx_mps, s.vy_mps))},
                {"intent", nullptr},
                {"length_m", s.length_m},
                {"phase", ""},
                {"mode", "idle"},
                {"revision", 0},
                {"mission", ""},
                {"phase_since_s", nullptr},
                {"failsafe", ""},
                {"dead_end", ""},
                {"desired_heading_deg", nullptr},
                {"rejection", ""},
                {"state_age_s", Age(fleet_at_, now)},
                {"status_age_s", nullptr}};
      // What its controller steered for at the step before (docs/conventions.md, "Intent").
      if (s.has_intent) {
        b["intent"] = {{"course_deg", CentiDeg(std::atan2(s.intent_vy_mps, s.intent_vx_mps))},
                       {"speed_mps", Milli(std::hypot(s.intent_vx_mps, s.intent_vy_mps))}};
      }
      if (auto it = statuses_.find(s.vehicle_id); it != statuses_.end()) {
        const msgs::BoatStatus& st = it->second.status;
        b["phase"] = st.phase;
        b["mode"] = std::string(msgs::ModeName(st.mode));
        b["revision"] = st.mission_revision;
        b["mission"] = st.mission_name;
        if (st.mission_revision) b["phase_since_s"] = Seconds(st.phase_since_ns);
        b["failsafe"] = st.failsafe;
        b["dead_end"] = st.dead_end;
        b["desired_heading_deg"] = CentiDeg(st.desired_heading_rad);
        if (st.rejected_revision) b["rejection"] = "revision " + std::to_string(st.rejected_revision) + ": " + st.rejection;
        b["status_age_s"] = Age(it->second.at, now);
      }
      boats.push_back(std::move(b));
    }
  }
  json contacts = json::array();
  for (const msgs::ContactList* list : LatestLists()) {
    const bool quiet = fleet_ && Seconds(fleet_->stamp_ns) - Seconds(list->stamp_ns) > kQuietListS;
    for (const auto& c : list->contacts) {
      // The fleet's own boats are drawn as boats.
      if (std::find(fleet_ids.begin(), fleet_ids.end(), c.contact_id) != fleet_ids.end()) continue;
      const bool ais = c.source == msgs::ContactSource::kAis;
      contacts.push_back({{"id", c.contact_id},
                          {"name", c.name},
                          {"mmsi", ais ? c.contact_id : ""},
                          {"source", std::string(msgs::SourceName(c.source))},
                          {"x_m", Milli(c.x_m)},
                          {"y_m", Milli(c.y_m)},
                          {"course_deg", CentiDeg(c.course_rad)},
                          {"speed_mps", Milli(c.speed_mps)},
                          {"radius_m", c.radius_m},
                          {"stale", c.stale || quiet}});
    }
  }
  json wind = nullptr;
  if (wind_) wind = {{"from_deg", CentiDeg(wind_->from_rad)}, {"speed_mps", Milli(wind_->speed_mps)}};
  return {{"epoch", epoch_ms_},
          {"t_s", fleet_ ? Seconds(fleet_->stamp_ns) : 0.0},
          {"step", fleet_ ? fleet_->step : 0},
          {"source", source_},
          {"finished", finished_},
          {"wind", wind},
          {"links", {{"shore_s", Age(shore_at_, now)}, {"contacts_s", Age(contacts_at_, now)}}},
          {"events_total", events_total_},
          {"boats", std::move(boats)},
          {"contacts", std::move(contacts)}};
}

json FleetPicture::Events(std::uint64_t since) const {
  json list = json::array();
  for (const auto& [seq, e] : events_) {
    if (seq <= since) continue;
    list.push_back({{"seq", seq},
                    {"t_s", Seconds(e.stamp_ns)},
                    {"kind", std::string(msgs::EventName(e.kind))},
                    {"source", e.source},
                    {"subject", e.subject},
                    {"other", e.other},
                    {"detail", e.detail},
                    // The wire has no "no position": an event at exactly (0, 0) is taken as one without.
                    {"x_m", e.x_m == 0 && e.y_m == 0 ? json(nullptr) : json(e.x_m)},
                    {"y_m", e.x_m == 0 && e.y_m == 0 ? json(nullptr) : json(e.y_m)}});
  }
  return {{"events", std::move(list)}, {"next", events_total_}, {"epoch", epoch_ms_}};
}

Result<json> FleetPicture::Mission(const std::string& boat) const {
  const msgs::Mission* running = RunningMission(boat);
  if (!running) return Error{"boat", "no mission heard that '" + boat + "' runs"};
  const mission::MissionSpec& spec = running->spec;
  json circles = json::array(), polygons = json::array();
  for (const auto& phase : spec.phases) {
    for (const auto& t : phase.transitions) {
      if (t.condition == mission::ConditionKind::kWithinRadius) {
        circles.push_back({{"center", Point(t.x, t.y)}, {"radius_m", t.radius_m}, {"phase", phase.name}});
      }
      if (!t.polygon.empty()) polygons.push_back(Polygon(t.polygon));
    }
  }
  std::string phase, tree;
  if (auto st = statuses_.find(boat); st != statuses_.end() && st->second.status.phase_index < spec.phases.size()) {
    phase = spec.phases[st->second.status.phase_index].name;
    tree = field::PrintFieldYaml(spec.phases[st->second.status.phase_index].field);
  }
  return json{{"boat", boat},          {"name", spec.name},   {"revision", running->revision}, {"phase", phase},
              {"tree", tree},          {"circles", circles},  {"polygons", polygons}};
}

Result<FieldInputs> FleetPicture::FieldInputsOf(const std::string& boat) const {
  const msgs::VehicleState* state = StateOf(boat);
  if (!state) return Error{"boat", "no state heard for '" + boat + "'"};
  const msgs::Mission* m = RunningMission(boat);
  auto st = statuses_.find(boat);
  if (m == nullptr || st == statuses_.end()) return Error{"boat", "'" + boat + "' runs no mission the view has heard"};
  FieldInputs in{boat, *state, *fleet_, {}, m->spec, st->second.status, wind_};
  for (const msgs::ContactList* list : LatestLists()) in.lists.push_back(*list);
  // The range the lists say the boats hear within; the scenario's for recordings made before
  // the list of every contact carried it.
  for (const auto& l : in.lists) in.contact_range_m = std::max(in.contact_range_m, l.range_m);
  if (in.contact_range_m <= 0 && scenario_) in.contact_range_m = scenario_->ais.range_m;
  return in;
}

Result<json> FleetPicture::Field(const std::string& boat, double extent_m, int grid) const {
  auto in = FieldInputsOf(boat);
  if (!in) return in.errors();
  return SampleField(*in, extent_m, grid);
}

Result<json> SampleField(const FieldInputs& in, double extent_m, int grid) {
  if (!(extent_m > 0 && extent_m <= 1e6)) return Error{"extent", "must be in (0, 1e6] metres"};
  if (grid < 2 || grid > 101) return Error{"grid", "must be 2 to 101 points a side"};
  const std::string& boat = in.boat;
  const msgs::VehicleState* state = &in.state;
  const msgs::BoatStatus& status = in.status;
  const std::optional<msgs::Wind>& wind = in.wind;
  // The controller where the boat's status says it stands, stepped once at the boat's state.
  mission::ResumePoint here{true, status.phase_index, status.phase_since_ns, status.bound, status.motor_stopped};
  auto created = mission::MissionController::Create(in.mission, here);
  if (!created) return created.errors();
  mission::MissionController controller = std::move(*created);
  std::vector<const msgs::ContactList*> lists;
  for (const auto& l : in.lists) lists.push_back(&l);
  boat::ContactPolicy policy;
  policy.range_m = in.contact_range_m;
  const boat::ContactPicture picture = boat::PictureContacts(boat, in.fleet, lists, state->stamp_ns, policy);
  mission::Situation situation;
  situation.t_s = Seconds(state->stamp_ns);
  situation.position = {state->x_m, state->y_m};
  situation.velocity = {state->vx_mps, state->vy_mps};
  situation.contacts = picture.views;
  const mission::Decision d = controller.Step(situation);
  if (!d.field) return Error{"boat", "'" + boat + "' has no active field"};
  const field::EvalContext ctx = boat::LiveContext(picture, *state, wind);
  json samples = json::array();
  const double step = extent_m / (grid - 1);
  for (int j = 0; j < grid; ++j) {
    for (int i = 0; i < grid; ++i) {
      const field::Vec2 p(state->x_m - extent_m / 2 + i * step, state->y_m - extent_m / 2 + j * step);
      const field::Vec2 v = d.field->Evaluate(p, ctx);
      samples.push_back(json::array({p.x(), p.y(), v.x(), v.y()}));
    }
  }
  // Where the field leads from the boat: unit steps of a hundredth of the extent, half of it ahead.
  json streamline = json::array({Point(state->x_m, state->y_m)});
  field::Vec2 p(state->x_m, state->y_m);
  for (int k = 0; k < 50; ++k) {
    const field::Vec2 v = d.field->Evaluate(p, ctx);
    const double n = v.norm();
    if (!(n > 1e-12)) break;
    p += v / n * (extent_m / 100);
    streamline.push_back(Point(p.x(), p.y()));
  }
  const std::string kind(vehicle::KindName(state->kind));
  return json{{"boat", boat},
              {"t_s", situation.t_s},
              {"phase", d.phase},
              {"center", Point(state->x_m, state->y_m)},
              {"extent_m", extent_m},
              {"grid", grid},
              {"samples", std::move(samples)},
              {"streamline", std::move(streamline)},
              {"desired_heading_deg", Deg(status.desired_heading_rad)},
              {"no_go", state->kind == vehicle::VesselKind::kSailboat ? NoGo(d.field->spec(), wind) : json(nullptr)},
              {"tree", field::PrintFieldYaml(d.field->spec())}};
}

}  // namespace vfleet::view
