#include "services/boat/contact_picture.hpp"

#include <cmath>
#include <string_view>
#include <unordered_map>

#include "common/msgs/contact_range.hpp"

namespace vfleet::boat {

ContactPicture PictureContacts(const std::string& self_id, const msgs::FleetState& fleet,
                               const std::vector<const msgs::ContactList*>& lists, std::uint64_t state_stamp_ns,
                               const ContactPolicy& policy) {
  ContactPicture out;
  for (const auto& other : fleet.states) {
    if (other.vehicle_id == self_id) continue;
    const Eigen::Vector2d intent(other.intent_vx_mps, other.intent_vy_mps);
    out.views.push_back({other.vehicle_id, {other.x_m, other.y_m}, std::atan2(other.vy_mps, other.vx_mps),
                         std::hypot(other.vx_mps, other.vy_mps), other.has_intent, intent});
    out.live.push_back({{other.x_m, other.y_m}, 0.0, {other.vx_mps, other.vy_mps}, other.length_m / 2,
                        other.kind == vehicle::VesselKind::kSailboat, other.has_intent, intent});
  }
  // One pass over the reports: each id is looked up once (a fleet boat's, or the report kept for
  // it so far), so a picture of n contacts costs n, not n squared; the kept reports stay in the
  // order first heard, which fixes the order of the field's sum.
  constexpr std::size_t kFleetBoat = static_cast<std::size_t>(-1);
  std::unordered_map<std::string_view, std::size_t> seen;
  std::size_t reports = 0;
  for (const msgs::ContactList* list : lists) reports += list->contacts.size();
  seen.reserve(fleet.states.size() + reports);
  for (const auto& other : fleet.states) {
    if (other.vehicle_id != self_id) seen.emplace(other.vehicle_id, kFleetBoat);
  }
  const msgs::VehicleState* own = nullptr;
  for (const auto& s : fleet.states) {
    if (s.vehicle_id == self_id) own = &s;
  }
  const bool ranged = policy.range_m > 0 && own != nullptr;
  std::vector<const msgs::Contact*> best;
  for (const msgs::ContactList* list : lists) {
    for (const auto& c : list->contacts) {
      if (c.contact_id == self_id || c.stale) continue;
      if (ranged && !msgs::ReportWithin(c, own->x_m, own->y_m, policy.range_m)) continue;
      const auto [at, fresh] = seen.emplace(c.contact_id, best.size());
      if (fresh) {
        best.push_back(&c);
      } else if (at->second != kFleetBoat && c.seen_ns > best[at->second]->seen_ns) {
        best[at->second] = &c;
      }
    }
  }
  for (const msgs::Contact* c : best) {
    const double age = c->seen_ns < state_stamp_ns ? static_cast<double>(state_stamp_ns - c->seen_ns) * 1e-9 : 0.0;
    if (age > policy.max_age_s) {
      ++out.too_old;
      continue;
    }
    const Eigen::Vector2d course(std::cos(c->course_rad), std::sin(c->course_rad));
    const Eigen::Vector2d v = c->speed_mps * course;
    Eigen::Vector2d p(c->x_m, c->y_m);
    if (age > 0) p += age * c->speed_mps * course;
    out.views.push_back({c->contact_id, p, c->course_rad, c->speed_mps});
    out.live.push_back({p, age * policy.uncertainty_mps, v, c->radius_m, false});
  }
  return out;
}

field::EvalContext LiveContext(const ContactPicture& picture, const msgs::VehicleState& own,
                               const std::optional<msgs::Wind>& wind) {
  field::EvalContext ctx;
  ctx.contacts = picture.live.data();
  ctx.contact_count = picture.live.size();
  if (wind) {
    ctx.has_wind = true;
    ctx.wind_from_rad = wind->from_rad;
  }
  ctx.has_own_motion = true;
  ctx.own_velocity = {own.vx_mps, own.vy_mps};
  ctx.own_heading_rad = own.heading_rad;
  ctx.own_sailboat = own.kind == vehicle::VesselKind::kSailboat;
  return ctx;
}

}  // namespace vfleet::boat
