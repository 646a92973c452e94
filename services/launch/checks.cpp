#include "services/launch/checks.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "common/mission/geometry.hpp"

namespace vfleet::launch {
namespace {

std::string Fmt(const char* format, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

CheckResult NoCollision(const scenario::CheckConfig& c, const Record& r) {
  int n = 0;
  std::string first;
  for (const auto& e : r.events) {
    if (e.kind != msgs::EventKind::kCollision) continue;
    if (!c.boat.empty() && e.subject != c.boat && e.other != c.boat) continue;
    if (n++ == 0) first = e.subject + " / " + e.other + Fmt(" at t=%.1f s (%.1f", static_cast<double>(e.stamp_ns) * 1e-9) + ", " + Fmt("%.1f) m", e.x_m) + ", " + e.detail;
  }
  return {c.name, n == 0, n == 0 ? "no collision event" : std::to_string(n) + " collision(s), first: " + first};
}

// The smallest centre distance between a boat and another boat or contact, at the same step.
CheckResult MinSeparation(const scenario::CheckConfig& c, const Record& r) {
  std::map<std::uint64_t, std::vector<std::pair<std::string, Eigen::Vector2d>>> boats, others;
  for (const auto& s : r.states) boats[s.step].push_back({s.vehicle, {s.x_m, s.y_m}});
  for (const auto& k : r.contacts) {
    if (k.source != msgs::ContactSource::kFleet) others[k.step].push_back({k.id, {k.x_m, k.y_m}});
  }
  double best = std::numeric_limits<double>::infinity();
  std::string who;
  double when = 0;
  for (const auto& [step, list] : boats) {
    std::vector<std::pair<std::string, Eigen::Vector2d>> all = list;
    if (auto it = others.find(step); it != others.end()) all.insert(all.end(), it->second.begin(), it->second.end());
    for (std::size_t i = 0; i < list.size(); ++i) {
      for (std::size_t j = 0; j < all.size(); ++j) {
        if (j < list.size() && j <= i) continue;
        if (!c.boat.empty() && list[i].first != c.boat && all[j].first != c.boat) continue;
        if (!c.other.empty() && list[i].first != c.other && all[j].first != c.other) continue;
        const double d = (list[i].second - all[j].second).norm();
        if (d < best) {
          best = d;
          who = list[i].first + " / " + all[j].first;
          when = static_cast<double>(step) * 1.0;
        }
      }
    }
  }
  if (!std::isfinite(best)) return {c.name, false, "no pair to measure"};
  double t = 0;
  for (const auto& s : r.states) {
    if (static_cast<double>(s.step) == when) {
      t = s.t_s;
      break;
    }
  }
  return {c.name, best >= c.min_m, Fmt("closest %.2f m", best) + " (" + who + Fmt(" at t=%.1f s)", t)};
}

CheckResult PhaseReached(const scenario::CheckConfig& c, const Record& r) {
  for (const auto& e : r.events) {
    if (e.kind == msgs::EventKind::kPhaseChange && e.subject == c.boat && e.source == c.boat && e.other == c.phase) {
      const double t = static_cast<double>(e.stamp_ns) * 1e-9;
      const bool limited = c.before_s < scenario::kNoTimeLimitS;
      return {c.name, t <= c.before_s, Fmt("entered at t=%.1f s", t) + (limited ? Fmt(" (limit %.1f s)", c.before_s) : "")};
    }
  }
  return {c.name, false, "never entered"};
}

CheckResult Area(const scenario::CheckConfig& c, const Record& r) {
  double until = c.to_s;
  if (!c.phase.empty()) {
    for (const auto& e : r.events) {
      if (e.kind == msgs::EventKind::kPhaseChange && e.subject == c.boat && e.other == c.phase) {
        until = std::min(until, static_cast<double>(e.stamp_ns) * 1e-9);
        break;
      }
    }
  }
  const bool inside_wanted = c.kind == scenario::CheckKind::kInsideArea;
  const StateRow* last = nullptr;
  std::size_t samples = 0;
  for (const auto& s : r.states) {
    if (s.vehicle != c.boat || s.t_s < c.from_s || s.t_s > until) continue;
    last = &s;
    ++samples;
    const Eigen::Vector2d p(s.x_m, s.y_m);
    const double out = mission::DistanceOutside(c.polygon, p);
    if (c.at_end) continue;
    if (inside_wanted && out > c.by_m) {
      return {c.name, false, Fmt("outside by %.1f m", out) + Fmt(" at t=%.1f s", s.t_s)};
    }
    if (!inside_wanted && out > c.by_m) {
      return {c.name, true, Fmt("outside by more than %.1f m", c.by_m) + Fmt(" at t=%.1f s", s.t_s)};
    }
  }
  if (!last) return {c.name, false, "no state recorded in the time window"};
  if (c.at_end) {
    const double out = mission::DistanceOutside(c.polygon, {last->x_m, last->y_m});
    const bool ok = inside_wanted ? out <= c.by_m : out >= c.by_m;
    return {c.name, ok, Fmt("at t=%.1f s: ", last->t_s) + (out > 0 ? Fmt("outside by %.1f m", out) : "inside")};
  }
  if (inside_wanted) return {c.name, true, std::to_string(samples) + Fmt(" samples inside up to t=%.1f s", last->t_s)};
  return {c.name, false, Fmt("never outside by more than %.1f m", c.by_m)};
}

CheckResult RadialError(const scenario::CheckConfig& c, const Record& r) {
  double worst = 0;
  double at = 0;
  std::size_t n = 0;
  for (const auto& s : r.states) {
    if (s.vehicle != c.boat || s.t_s < c.from_s || s.t_s > c.to_s) continue;
    const double e = std::abs((Eigen::Vector2d(s.x_m, s.y_m) - c.centre).norm() - c.radius_m);
    if (e > worst) {
      worst = e;
      at = s.t_s;
    }
    ++n;
  }
  if (n == 0) return {c.name, false, "no state recorded in the time window"};
  return {c.name, worst <= c.max_m, Fmt("largest radial error %.2f m", worst) + Fmt(" at t=%.1f s", at)};
}

}  // namespace

std::vector<CheckResult> EvaluateChecks(const scenario::Scenario& s, const Record& r) {
  std::vector<CheckResult> out;
  for (const auto& c : s.checks) {
    switch (c.kind) {
      case scenario::CheckKind::kNoCollision: out.push_back(NoCollision(c, r)); break;
      case scenario::CheckKind::kMinSeparation: out.push_back(MinSeparation(c, r)); break;
      case scenario::CheckKind::kPhaseReached: out.push_back(PhaseReached(c, r)); break;
      case scenario::CheckKind::kInsideArea:
      case scenario::CheckKind::kOutsideArea: out.push_back(Area(c, r)); break;
      case scenario::CheckKind::kRadialError: out.push_back(RadialError(c, r)); break;
    }
  }
  if (!r.finished) out.push_back({"run completed", false, "the run ended before the physics clock finished"});
  return out;
}

}  // namespace vfleet::launch
