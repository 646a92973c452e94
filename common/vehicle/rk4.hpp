#pragma once
// Classic fixed-step Runge-Kutta 4, shared by the boat models. Fixed steps, not adaptive ones,
// so that a track is a pure function of its inputs and the same on every run.

#include <cmath>

namespace vfleet::vehicle {

// Integrates x' = f(t, x) from (t0, x0) over `duration` in n = ceil(duration / max_step) equal
// steps, n >= 1. A tiny tolerance keeps a ratio that rounding left a hair above an integer
// (0.30000000000000004 / 0.1) from costing one more step.
template <typename F, typename X>
X Rk4Integrate(const F& f, double t0, X x, double duration, double max_step) {
  const double ratio = duration / max_step;
  long long n = ratio < 1e12 ? static_cast<long long>(std::ceil(ratio - 1e-9)) : 1000000000000LL;
  if (n < 1) n = 1;
  const double h = duration / static_cast<double>(n);
  for (long long i = 0; i < n; ++i) {
    const double t = t0 + static_cast<double>(i) * h;
    const X k1 = f(t, x);
    const X k2 = f(t + 0.5 * h, X(x + (0.5 * h) * k1));
    const X k3 = f(t + 0.5 * h, X(x + (0.5 * h) * k2));
    const X k4 = f(t + h, X(x + h * k3));
    x = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

}  // namespace vfleet::vehicle
