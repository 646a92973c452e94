#include "services/ais_broadcast/contact_range.hpp"

#include "common/msgs/contact_range.hpp"
#include "common/vehicle/vessel.hpp"

namespace vfleet::ais_broadcast {

double FastestOverGroundMps() { return 2 * vehicle::kStrongestWindMps + vehicle::kStrongestCurrentMps; }

double WidenedRange(double range_m, std::uint64_t known_ns, std::uint64_t stamp_ns) {
  const double since_s = stamp_ns > known_ns ? static_cast<double>(stamp_ns - known_ns) * 1e-9 : 0.0;
  return range_m + FastestOverGroundMps() * since_s;
}

std::vector<msgs::Contact> ContactsWithin(const std::vector<msgs::Contact>& all, const Eigen::Vector2d& at,
                                          double radius_m) {
  std::vector<msgs::Contact> out;
  for (const auto& c : all) {
    if (msgs::ReportWithin(c, at.x(), at.y(), radius_m)) out.push_back(c);
  }
  return out;
}

}  // namespace vfleet::ais_broadcast
