#include "common/vehicle/wind.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/core/angles.hpp"

namespace vfleet::vehicle {

double TowardRad(const Wind& wind) noexcept { return WrapPi(wind.from_rad + kPi); }

Eigen::Vector2d WindVelocity(const Wind& wind) noexcept {
  const double psi = TowardRad(wind);
  return wind.speed_mps * Eigen::Vector2d(std::cos(psi), std::sin(psi));
}

Wind WindFromVelocity(const Eigen::Vector2d& velocity_mps) noexcept {
  const double speed = velocity_mps.norm();
  if (speed == 0.0) return Wind{0.0, 0.0};
  return Wind{WrapPi(std::atan2(velocity_mps.y(), velocity_mps.x()) + kPi), speed};
}

namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("WindModel: " + what);
}

}  // namespace

WindModel::WindModel(Wind mean, GustParams gusts) : mean_(mean), gusts_(gusts), rng_(gusts.seed) {
  Require(std::isfinite(mean.from_rad), "mean.from_rad must be finite");
  Require(std::isfinite(mean.speed_mps) && mean.speed_mps >= 0.0, "mean.speed_mps must be >= 0");
  Require(std::isfinite(gusts.speed_std_mps) && gusts.speed_std_mps >= 0.0,
          "gusts.speed_std_mps must be >= 0");
  Require(std::isfinite(gusts.direction_std_rad) && gusts.direction_std_rad >= 0.0,
          "gusts.direction_std_rad must be >= 0");
  Require(std::isfinite(gusts.time_constant_s) && gusts.time_constant_s > 0.0,
          "gusts.time_constant_s must be > 0");
  Require(std::isfinite(gusts.knot_period_s) && gusts.knot_period_s > 0.0,
          "gusts.knot_period_s must be > 0");
  gusty_ = gusts.speed_std_mps > 0.0 || gusts.direction_std_rad > 0.0;
  if (gusty_) {
    // Start from the stationary distribution, so the first minutes are like any others.
    const double s = StandardNormal();
    const double d = StandardNormal();
    knots_.push_back({gusts_.speed_std_mps * s, gusts_.direction_std_rad * d});
  }
}

double WindModel::StandardNormal() {
  // Box-Muller on our own uniforms: std::normal_distribution's algorithm is left to each
  // standard library, and the same seed must give the same gusts with any of them.
  if (spare_ready_) {
    spare_ready_ = false;
    return spare_;
  }
  constexpr double kTwoPow53 = 9007199254740992.0;
  const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) / (kTwoPow53 + 1.0);  // (0, 1)
  const double u2 = static_cast<double>(rng_() >> 11) / kTwoPow53;                  // [0, 1)
  const double radius = std::sqrt(-2.0 * std::log(u1));
  spare_ = radius * std::sin(2.0 * kPi * u2);
  spare_ready_ = true;
  return radius * std::cos(2.0 * kPi * u2);
}

void WindModel::AdvanceTo(double t_s) {
  if (!gusty_ || !(t_s > horizon_s_)) return;
  const double period = gusts_.knot_period_s;
  // Keep the knot at or before the interval's start; older ones can never be asked for again.
  const auto keep_from = static_cast<std::size_t>(std::floor(horizon_s_ / period));
  if (keep_from > first_) {
    const std::size_t drop = std::min(keep_from - first_, knots_.size() - 1);
    knots_.erase(knots_.begin(), knots_.begin() + static_cast<std::ptrdiff_t>(drop));
    first_ += drop;
  }
  horizon_s_ = t_s;
  const auto last_needed = static_cast<std::size_t>(std::ceil(t_s / period));
  // Exact OU transition over one knot period: x' = a x + sigma sqrt(1 - a^2) n.
  const double a = std::exp(-period / gusts_.time_constant_s);
  const double b = std::sqrt(1.0 - a * a);
  while (first_ + knots_.size() <= last_needed) {
    const Knot last = knots_.back();
    const double ns = StandardNormal();
    const double nd = StandardNormal();
    knots_.push_back({a * last.speed_mps + b * gusts_.speed_std_mps * ns,
                      a * last.direction_rad + b * gusts_.direction_std_rad * nd});
  }
}

Wind WindModel::At(double t_s) const noexcept {
  if (!gusty_) return mean_;
  const double local = t_s / gusts_.knot_period_s - static_cast<double>(first_);
  const double k = std::clamp(local, 0.0, static_cast<double>(knots_.size() - 1));
  const auto i = static_cast<std::size_t>(k);
  const std::size_t j = std::min(i + 1, knots_.size() - 1);
  const double f = k - static_cast<double>(i);
  const double ds = (1.0 - f) * knots_[i].speed_mps + f * knots_[j].speed_mps;
  const double dd = (1.0 - f) * knots_[i].direction_rad + f * knots_[j].direction_rad;
  return Wind{WrapPi(mean_.from_rad + dd), std::max(0.0, mean_.speed_mps + ds)};
}

}  // namespace vfleet::vehicle
