#include "common/mission/dead_end.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "common/core/angles.hpp"
#include "common/field/encounter.hpp"

namespace vfleet::mission {
namespace {

constexpr double kWindowS = 120;
constexpr double kVanishingField = 0.02;
constexpr double kVanishingForS = 10;
constexpr double kStalledMps = 0.2;
constexpr double kStalledForS = 10;
constexpr double kIronsMps = 0.3;
constexpr double kIronsForS = 10;
constexpr double kBecalmedMps = 0.5;
constexpr double kNoGoHalfAngleRad = DegToRad(45.0);
constexpr double kCirclingTurnsRad = 2 * 2 * kPi;
constexpr double kCirclingRadiusM = 40;
constexpr double kUnavoidableWithinS = 3;

constexpr std::array<std::string_view, 6> kNames = {"", "vanishing_field", "stalled", "in_irons", "circling",
                                                    "unavoidable"};

std::string Printf(const char* format, double a, double b = 0, double c = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

}  // namespace

std::string_view DeadEndName(DeadEndKind kind) noexcept { return kNames[static_cast<std::size_t>(kind)]; }

std::optional<DeadEndKind> ParseDeadEnd(std::string_view name) noexcept {
  for (std::size_t i = 1; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<DeadEndKind>(i);
  }
  return std::nullopt;
}

std::string_view DeadEndNames() noexcept { return "vanishing_field, stalled, in_irons, circling, unavoidable"; }

DeadEndDetector::Result DeadEndDetector::Update(const DeadEndInput& in) {
  DeadEnd next = Judge(in);
  const bool changed = next.kind != current_.kind;
  if (!changed && next.kind != DeadEndKind::kNone) next.since_s = current_.since_s;  // the same episode
  current_ = std::move(next);
  return {current_, changed};
}

DeadEnd DeadEndDetector::Judge(const DeadEndInput& in) {
  if (!in.steering) {
    Clear();
    return {};
  }
  const double forward = in.velocity.dot(Eigen::Vector2d(std::cos(in.heading_rad), std::sin(in.heading_rad)));
  const double turn = window_.empty() ? 0.0 : WrapPi(in.heading_rad - window_.back().heading_rad);
  const double total = window_.empty() ? 0.0 : window_.back().total_turn_rad + turn;
  const std::uint64_t seq = next_seq_++;
  window_.push_back(
      {in.t_s, in.position, in.velocity.norm(), forward, in.heading_rad, in.field.norm(), turn, total, seq});
  while (!least_total_.empty() && least_total_.back().total_turn_rad >= total) least_total_.pop_back();
  least_total_.push_back({seq, total});
  while (!greatest_total_.empty() && greatest_total_.back().total_turn_rad <= total) greatest_total_.pop_back();
  greatest_total_.push_back({seq, total});
  while (!window_.empty() && window_.front().t_s < in.t_s - kWindowS) {
    if (least_total_.front().seq == window_.front().seq) least_total_.pop_front();
    if (greatest_total_.front().seq == window_.front().seq) greatest_total_.pop_front();
    window_.pop_front();
  }

  for (std::size_t i = 0; i < in.contact_count; ++i) {
    const field::LiveContact& c = in.contacts[i];
    const field::Approach a = field::ClosestApproach(in.position, in.velocity, c.position, c.velocity);
    if (a.in_s <= kUnavoidableWithinS && a.distance_m < in.own_radius_m + c.radius_m) {
      const std::string id = in.contact_name ? in.contact_name(i) : "contact " + std::to_string(i);
      return {DeadEndKind::kUnavoidable, in.t_s,
              "closest approach " + Printf("%.1f m in %.1f s", a.distance_m, a.in_s) + " to " + id +
                  ", under the hulls' sizes",
              id};
    }
  }
  // The earliest time from which every sample up to now satisfies `holds` (now + 1 if the
  // newest does not).
  auto run_since = [&](auto holds) {
    double since = in.t_s + 1;
    for (auto it = window_.rbegin(); it != window_.rend() && holds(*it); ++it) since = it->t_s;
    return since;
  };
  if (in.sailboat && in.has_wind && in.wind_speed_mps >= kBecalmedMps) {
    const double since = run_since([&](const Sample& s) {
      return s.forward < kIronsMps && std::abs(WrapPi(s.heading_rad - in.wind_from_rad)) < kNoGoHalfAngleRad;
    });
    if (in.t_s - since >= kIronsForS) {
      return {DeadEndKind::kInIrons, since,
              Printf("head to wind (within 45 deg), under %.1f m/s ahead for %.1f s", kIronsMps, in.t_s - since), ""};
    }
  }
  const double stalled = run_since([](const Sample& s) { return s.speed < kStalledMps && s.field_norm >= kVanishingField; });
  if (in.t_s - stalled >= kStalledForS) {
    double lo = 0, hi = 0, unwrapped = 0;
    bool first = true;
    for (const auto& s : window_) {
      if (s.t_s < stalled) continue;
      if (!first) unwrapped += s.turn_rad;
      first = false;
      lo = std::min(lo, unwrapped);
      hi = std::max(hi, unwrapped);
    }
    return {DeadEndKind::kStalled, stalled,
            Printf("under %.1f m/s for %.1f s, heading swinging over %.0f deg", kStalledMps, in.t_s - stalled,
                   RadToDeg(hi - lo)),
            ""};
  }
  // Turned twice round one way from some sample j, without getting 40 m from where it was then.
  double turned = 0, farthest = 0;
  for (std::size_t i = MayHaveCircled() ? window_.size() : 0; i-- > 1;) {
    turned += window_[i].turn_rad;
    const Sample& j = window_[i - 1];
    if (std::abs(turned) >= kCirclingTurnsRad) {
      for (std::size_t k = i - 1; k < window_.size(); ++k) farthest = std::max(farthest, (window_[k].position - j.position).norm());
      if (farthest <= kCirclingRadiusM) {
        return {DeadEndKind::kCircling, j.t_s,
                Printf("two turns in %.1f s within %.0f m", in.t_s - j.t_s, farthest), ""};
      }
      break;
    }
  }
  const double vanishing = run_since([](const Sample& s) { return s.field_norm < kVanishingField; });
  if (in.t_s - vanishing >= kVanishingForS) {
    return {DeadEndKind::kVanishingField, vanishing,
            Printf("the field under %.2f for %.1f s", kVanishingField, in.t_s - vanishing), ""};
  }
  return {};
}

void DeadEndDetector::Clear() {
  window_.clear();
  least_total_.clear();
  greatest_total_.clear();
}

bool DeadEndDetector::MayHaveCircled() const {
  if (window_.empty()) return false;
  const double newest = window_.back().total_turn_rad;
  const double reach =
      std::max(newest - least_total_.front().total_turn_rad, greatest_total_.front().total_turn_rad - newest);
  // The scan sums the turns one by one; the totals differ from its sums by rounding only (and a
  // total that is not a number leaves the answer to the scan).
  return !(reach < kCirclingTurnsRad - 1e-9);
}

}  // namespace vfleet::mission
