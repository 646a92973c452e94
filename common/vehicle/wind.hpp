#pragma once
// True wind for the boat models: a mean wind plus optional seeded gusts.
//
// Our convention (docs/conventions.md): the wind is given by the direction it blows FROM,
// in radians counter-clockwise from east, and its speed. Jaulin's equations
// (docs/models.md §0) use psi, the direction it blows TOWARD; TowardRad() is the one place
// where the two meet, at the model's boundary.

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace vfleet::vehicle {

struct Wind {
  double from_rad = 0.0;   // direction the wind blows from, CCW from east
  double speed_mps = 0.0;  // >= 0
};

// psi of docs/models.md §0: the direction the wind blows toward, wrapped to (-pi, pi].
double TowardRad(const Wind& wind) noexcept;
// The air's velocity over ground, speed * (cos psi, sin psi).
Eigen::Vector2d WindVelocity(const Wind& wind) noexcept;
// From a velocity vector back to (from, speed); a zero vector gives from = 0.
Wind WindFromVelocity(const Eigen::Vector2d& velocity_mps) noexcept;

// Gusts: two independent Ornstein-Uhlenbeck processes, one on the speed and one on the
// direction, each with stationary standard deviation `*_std` and correlation time
// `time_constant_s`. OU is the simplest stationary, mean-reverting random process with a
// tunable time scale, which is all a guidance test needs from gusts (no spectrum is claimed).
// The process is sampled exactly (no discretisation error) on knots every `knot_period_s` and
// interpolated linearly between them, so the wind seen at a given time does not depend on the
// integrator's step. Zero standard deviations (the default) mean a steady wind.
struct GustParams {
  double speed_std_mps = 0.0;
  double direction_std_rad = 0.0;
  double time_constant_s = 10.0;
  double knot_period_s = 0.5;
  std::uint64_t seed = 1;
};

// The wind a model feels: mean + gusts, a deterministic function of (mean, gusts, t).
// Time only moves forward. Knots are drawn lazily and old ones dropped, so a run of any length
// keeps a few knots: AdvanceTo(t1) opens the interval [t0, t1], t0 being the previous
// AdvanceTo() argument (0 at first), and At(t) is valid for t in it. The models call
// AdvanceTo(end of step) at the start of every integration step.
// The gusty speed is clipped at zero (a negative speed would flip the direction).
class WindModel {
 public:
  WindModel() : WindModel(Wind{}) {}
  explicit WindModel(Wind mean, GustParams gusts = {});

  // Draws the knots up to t_s and drops those before the previous interval's end. Allocates
  // only when an interval spans more knots than any before (so, in practice, once).
  void AdvanceTo(double t_s);
  // The wind at t_s, within the open interval; outside it the nearest kept knot is held.
  Wind At(double t_s) const noexcept;

  const Wind& mean() const noexcept { return mean_; }
  const GustParams& gusts() const noexcept { return gusts_; }
  bool gusty() const noexcept { return gusty_; }

 private:
  struct Knot {
    double speed_mps;
    double direction_rad;
  };
  double StandardNormal();

  Wind mean_;
  GustParams gusts_;
  bool gusty_ = false;
  std::mt19937_64 rng_;  // fully specified by the standard: same seed, same bits everywhere
  bool spare_ready_ = false;
  double spare_ = 0.0;
  std::vector<Knot> knots_;  // deviations from the mean; knots_[i] is at (first_ + i) * period
  std::size_t first_ = 0;
  double horizon_s_ = 0.0;  // the last AdvanceTo() argument
};

}  // namespace vfleet::vehicle
