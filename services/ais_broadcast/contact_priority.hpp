#pragma once
// The order in which a step's contacts go out when they take more than one list, and which stay
// when they are more than the pages carry: the fleet's own boats first, then every other contact
// by its best rank among the boats' nearest-first orders, and last those in no boat's
// RankDepth nearest, nearest to the fleet first. Each boat's nearest contact comes in the first
// page, and its nearest few survive an overflow (with room for C contacts, its C / boats
// nearest), wherever the boat is: ranking by the distance to the fleet as a whole would let the
// boats in a crowd take every place.

#include <algorithm>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "common/msgs/messages.hpp"

namespace vfleet::ais_broadcast {

// How deep each boat's order is ranked: twice its fair share of the contacts (at least 16). An
// overflow leaves room for more than the contacts' share per boat, so what each boat keeps of
// it is decided by rank.
inline std::size_t RankDepth(std::size_t contacts, std::size_t boats) {
  return std::max<std::size_t>(16, 2 * contacts / std::max<std::size_t>(1, boats));
}

// Indices into `contacts`, first to last. Ties (the same rank) go nearer first, then in the
// given order: the result depends on nothing else. With no fleet position known, contacts go
// nearest to the origin first.
std::vector<std::size_t> PriorityOrder(const std::vector<msgs::Contact>& contacts,
                                       const std::vector<Eigen::Vector2d>& fleet);

}  // namespace vfleet::ais_broadcast
