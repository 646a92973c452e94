#pragma once
// A boat's own contact list (scenario ais.range_m, transport::kBoatContactsTopic): the reports
// it may need, cut where the broadcaster last knew the boat to be. The boat then keeps exactly
// the reports within the range of where it is at the step it answers (boat/contact_picture.hpp),
// so the list only has to hold them all: it is widened by how far the boat can have gone since
// that position was stamped. What the boat sees therefore does not depend on how late the
// broadcaster heard the fleet, and a lock-step run stays byte-identical.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "common/msgs/messages.hpp"

namespace vfleet::ais_broadcast {

// Faster over ground than any boat goes: a sailboat makes at most about twice the wind's speed
// (docs/models.md), a motorboat far less, and the current adds to either.
double FastestOverGroundMps();

// The radius to cut at for a boat known at `known_ns` and a list stamped `stamp_ns`.
double WidenedRange(double range_m, std::uint64_t known_ns, std::uint64_t stamp_ns);

// The reports of `all` whose position is within `radius_m` of `at`, in their order.
std::vector<msgs::Contact> ContactsWithin(const std::vector<msgs::Contact>& all, const Eigen::Vector2d& at,
                                          double radius_m);

}  // namespace vfleet::ais_broadcast
