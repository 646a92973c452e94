#include "services/ais_broadcast/contact_priority.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

namespace vfleet::ais_broadcast {
namespace {

// Squared distance: it orders as the distance does, without a square root per contact and boat.
// Anything not finite (a position gone wrong) counts as infinitely far, so that the sort's
// order stays a strict weak one.
double SquaredDistance(const msgs::Contact& c, const Eigen::Vector2d& p) {
  const double dx = c.x_m - p.x(), dy = c.y_m - p.y();
  const double d2 = dx * dx + dy * dy;
  return d2 <= std::numeric_limits<double>::max() ? d2 : std::numeric_limits<double>::infinity();
}

}  // namespace

// Each boat selects and sorts only its RankDepth nearest, not every contact: with 50 boats among
// 1000 contacts that is 40 each. The keys (squared distance, index) are unique, so the selection
// and the sort give exactly the ranks of a stable sort by distance.
std::vector<std::size_t> PriorityOrder(const std::vector<msgs::Contact>& contacts,
                                       const std::vector<Eigen::Vector2d>& fleet) {
  const std::size_t n = contacts.size();
  const std::vector<Eigen::Vector2d> from = fleet.empty() ? std::vector<Eigen::Vector2d>{Eigen::Vector2d::Zero()} : fleet;
  const auto group = [&](std::size_t i) { return contacts[i].source == msgs::ContactSource::kFleet ? 0 : 1; };
  // The others, ranked per boat (the fleet's own entries go first anyway: they take no rank).
  std::vector<std::size_t> others;
  others.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (group(i) != 0) others.push_back(i);
  }
  std::vector<std::size_t> best_rank(n, std::numeric_limits<std::size_t>::max());
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  const std::size_t depth = std::min(others.size(), RankDepth(others.size(), from.size()));
  std::vector<std::pair<double, std::size_t>> by_distance(others.size());  // (squared distance, index)
  for (const Eigen::Vector2d& boat : from) {
    for (std::size_t k = 0; k < others.size(); ++k) {
      const std::size_t i = others[k];
      by_distance[k] = {SquaredDistance(contacts[i], boat), i};
      nearest[i] = std::min(nearest[i], by_distance[k].first);
    }
    const auto last = by_distance.begin() + static_cast<std::ptrdiff_t>(depth);
    std::nth_element(by_distance.begin(), last, by_distance.end());
    std::sort(by_distance.begin(), last);
    for (std::size_t rank = 0; rank < depth; ++rank) {
      std::size_t& best = best_rank[by_distance[rank].second];
      best = std::min(best, rank);
    }
  }
  std::vector<std::tuple<int, std::size_t, double, std::size_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) keyed[i] = {group(i), best_rank[i], nearest[i], i};
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = std::get<3>(keyed[k]);
  return order;
}

}  // namespace vfleet::ais_broadcast
