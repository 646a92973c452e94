#include "services/ais_broadcast/contact_priority.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace vfleet::ais_broadcast {

std::vector<std::size_t> PriorityOrder(const std::vector<msgs::Contact>& contacts,
                                       const std::vector<Eigen::Vector2d>& fleet) {
  const std::size_t n = contacts.size();
  const std::vector<Eigen::Vector2d> from = fleet.empty() ? std::vector<Eigen::Vector2d>{Eigen::Vector2d::Zero()} : fleet;
  std::vector<std::size_t> best_rank(n, std::numeric_limits<std::size_t>::max());
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> order(n);
  std::vector<double> distance(n);
  const auto fleet_first = [&](std::size_t i) { return contacts[i].source == msgs::ContactSource::kFleet ? 0 : 1; };
  // The others, ranked per boat (the fleet's own entries go first anyway: they take no rank).
  std::vector<std::size_t> others;
  for (std::size_t i = 0; i < n; ++i) {
    if (fleet_first(i) != 0) others.push_back(i);
  }
  for (const Eigen::Vector2d& boat : from) {
    for (std::size_t i : others) {
      distance[i] = std::hypot(contacts[i].x_m - boat.x(), contacts[i].y_m - boat.y());
      nearest[i] = std::min(nearest[i], distance[i]);
    }
    order = others;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return distance[a] < distance[b]; });
    for (std::size_t rank = 0; rank < order.size(); ++rank) best_rank[order[rank]] = std::min(best_rank[order[rank]], rank);
  }
  order.resize(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (fleet_first(a) != fleet_first(b)) return fleet_first(a) < fleet_first(b);
    if (best_rank[a] != best_rank[b]) return best_rank[a] < best_rank[b];
    return nearest[a] < nearest[b];
  });
  return order;
}

}  // namespace vfleet::ais_broadcast
