// The dead-end detector: each kind from a boat's own motion, and nothing from a boat that makes way.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <random>
#include <utility>

#include "common/core/angles.hpp"
#include "common/mission/dead_end.hpp"

namespace vfleet::mission {
namespace {

// A boat at p, moving with v, heading h, steering by field f, at time t.
DeadEndInput Step(double t, Eigen::Vector2d p, Eigen::Vector2d v, double h, Eigen::Vector2d f) {
  DeadEndInput in;
  in.t_s = t;
  in.position = p;
  in.velocity = v;
  in.heading_rad = h;
  in.field = f;
  return in;
}

// Runs `make(t)` every 0.1 s from 0 to `until_s`; returns the detector's state and the first
// time it named `kind` (-1: never).
std::pair<DeadEnd, double> Run(double until_s, DeadEndKind kind, const std::function<DeadEndInput(double)>& make) {
  DeadEndDetector d;
  double first = -1;
  for (int i = 0; i <= static_cast<int>(until_s * 10); ++i) {
    const double t = i * 0.1;
    const auto r = d.Update(make(t));
    if (first < 0 && r.now.kind == kind) first = t;
  }
  return {d.current(), first};
}

TEST_CASE("a boat making way along its field is in no dead end", "[mission][dead_end]") {
  const auto [state, first] = Run(200, DeadEndKind::kNone, [](double t) {
    return Step(t, {1.2 * t, 0}, {1.2, 0}, 0, {1, 0});
  });
  CHECK(state.kind == DeadEndKind::kNone);
  // Nor one loitering on a 40 m circle at 1.2 m/s (a turn in 209 s).
  const auto [loiter, _] = Run(400, DeadEndKind::kCircling, [](double t) {
    const double w = 1.2 / 40, a = w * t;
    return Step(t, {40 * std::cos(a), 40 * std::sin(a)}, {-1.2 * std::sin(a), 1.2 * std::cos(a)}, a + kPi / 2, {0, 1});
  });
  CHECK(loiter.kind == DeadEndKind::kNone);
}

TEST_CASE("a vanishing field for 10 s", "[mission][dead_end]") {
  const auto [state, first] = Run(30, DeadEndKind::kVanishingField, [](double t) {
    return Step(t, {0, 0}, {0, 0}, 0, t < 10 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0.001, 0));
  });
  CHECK(state.kind == DeadEndKind::kVanishingField);
  CHECK(first == Approx(20));
  CHECK(state.since_s == Approx(10));
}

TEST_CASE("stalled: no way made for 10 s against a field, the heading's swing reported", "[mission][dead_end]") {
  const auto [state, first] = Run(30, DeadEndKind::kStalled, [](double t) {
    return Step(t, {0, 0}, {0.05, 0}, 0.5 * std::sin(t), {1, 0});  // heading swinging +-0.5 rad
  });
  CHECK(state.kind == DeadEndKind::kStalled);
  CHECK(first == Approx(10));
  CHECK_THAT(state.detail, Catch::Matchers::Contains("heading swinging over 57 deg"));
}

TEST_CASE("a sailboat in irons: head to wind, going astern, for 10 s", "[mission][dead_end]") {
  auto irons = [](double t) {
    DeadEndInput in = Step(t, {-0.5 * t, 0}, {-0.5, 0}, DegToRad(10), {1, 0});  // driven astern at 0.5 m/s
    in.sailboat = true;
    in.has_wind = true;
    in.wind_from_rad = 0;
    in.wind_speed_mps = 4;
    return in;
  };
  const auto [state, first] = Run(20, DeadEndKind::kInIrons, irons);
  CHECK(state.kind == DeadEndKind::kInIrons);
  CHECK(first == Approx(10));
  // Becalmed, the same boat has no wind to be head to: it is stalled against its field.
  const auto [calm, calm_first] = Run(20, DeadEndKind::kStalled, [&](double t) {
    DeadEndInput in = irons(t);
    in.velocity = {-0.1, 0};
    in.wind_speed_mps = 0.2;
    return in;
  });
  CHECK(calm.kind == DeadEndKind::kStalled);
  CHECK(calm_first == Approx(10));
  // The same motion on a reach (wind from the north) is not in irons; without a wind measured
  // nothing can be told.
  const auto [reach, _] = Run(20, DeadEndKind::kInIrons, [&](double t) {
    DeadEndInput in = irons(t);
    in.wind_from_rad = kPi / 2;
    return in;
  });
  CHECK(reach.kind != DeadEndKind::kInIrons);
  // A tack crosses the no-go zone slowly, turning (13 deg/s for 7 s, as the sailboat model's):
  // not in irons.
  const auto [tack, when] = Run(20, DeadEndKind::kInIrons, [&](double t) {
    DeadEndInput in = irons(t);
    in.wind_from_rad = DegToRad(90);
    in.velocity = {0.1, 0};
    in.heading_rad = DegToRad(std::min(45 + 13 * t, 150.0));
    return in;
  });
  CHECK(when < 0);
}

TEST_CASE("circling: two tight turns without getting anywhere", "[mission][dead_end]") {
  const auto [state, first] = Run(120, DeadEndKind::kCircling, [](double t) {
    const double w = 1.2 / 8, a = w * t;  // an 8 m circle: a turn in 42 s
    return Step(t, {8 * std::cos(a), 8 * std::sin(a)}, {-1.2 * std::sin(a), 1.2 * std::cos(a)}, a + kPi / 2, {0, 1});
  });
  CHECK(state.kind == DeadEndKind::kCircling);
  CHECK(first == Approx(4 * kPi / (1.2 / 8)).margin(0.2));
}

TEST_CASE("unavoidable: a contact passing nearer than the hulls within 3 s", "[mission][dead_end]") {
  DeadEndDetector d;
  DeadEndInput in = Step(0, {0, 0}, {1.2, 0}, 0, {1, 0});
  field::LiveContact ferry{{20, 0.5}, 0.0, {-3, 0}, 1.5, false};  // meets in 4.8 s: not yet
  in.contacts = &ferry;
  in.contact_count = 1;
  in.contact_name = [](std::size_t) { return std::string("ferry"); };
  CHECK(d.Update(in).now.kind == DeadEndKind::kNone);
  in.t_s = 0.1;
  ferry.position = {10, 0.5};  // 2.4 s
  const auto r = d.Update(in);
  CHECK(r.changed);
  CHECK(r.now.kind == DeadEndKind::kUnavoidable);
  CHECK(r.now.other == "ferry");
  in.t_s = 0.2;
  ferry.position = {10, 5};  // passing 5 m off: clear
  CHECK(d.Update(in).now.kind == DeadEndKind::kNone);
}

TEST_CASE("a halted boat is judged afresh once it steers again", "[mission][dead_end]") {
  DeadEndDetector d;
  for (int i = 0; i < 150; ++i) {
    DeadEndInput in = Step(i * 0.1, {0, 0}, {0, 0}, 0, {1, 0});
    in.steering = i != 120;  // halted for one step at 12 s
    d.Update(in);
  }
  CHECK(d.current().kind == DeadEndKind::kNone);  // 2.9 s of stall since
}

// The circling test in its plainest form, for comparison: from the newest sample back, the first
// sample j from which the boat has turned twice round one way, then whether it stayed within 40 m
// of where it was at j.
bool CirclesByScan(const std::deque<DeadEndInput>& window) {
  double turned = 0;
  for (std::size_t i = window.size(); i-- > 1;) {
    turned += WrapPi(window[i].heading_rad - window[i - 1].heading_rad);
    if (std::abs(turned) < 4 * kPi) continue;
    double farthest = 0;
    for (std::size_t k = i - 1; k < window.size(); ++k) {
      farthest = std::max(farthest, (window[k].position - window[i - 1].position).norm());
    }
    return farthest <= 40;
  }
  return false;
}

TEST_CASE("circling is judged as a scan of the whole window would judge it, at every step", "[mission][dead_end]") {
  // A boat that turns at varying rates both ways, sometimes tight and sometimes wide, wandering
  // off and back, halted now and then, for 900 s (the 120 s window slides many times).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  DeadEndDetector d;
  std::deque<DeadEndInput> window;
  double heading = 0, rate = 0;
  Eigen::Vector2d p(0, 0);
  int circling = 0, not_circling = 0, halts = 0;
  for (int i = 0; i <= 9000; ++i) {
    const double t = i * 0.1;
    if (i % 150 == 0) rate = (unit(random) < 0.5 ? -1 : 1) * unit(random) * 0.8;  // up to 0.8 rad/s
    heading += rate * 0.1;
    const Eigen::Vector2d v = 1.0 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    p += 0.1 * v;
    DeadEndInput in = Step(t, p, v, WrapPi(heading), {1, 0});
    in.steering = unit(random) > 0.001;
    const auto judged = d.Update(in).now.kind;
    if (!in.steering) {
      ++halts;
      window.clear();
      CHECK(judged == DeadEndKind::kNone);
      continue;
    }
    window.push_back(in);
    while (window.front().t_s < t - 120) window.pop_front();
    const bool expected = CirclesByScan(window);
    REQUIRE((judged == DeadEndKind::kCircling) == expected);
    (expected ? circling : not_circling) += 1;
  }
  // Both answers came up many times, and the halts cleared the window.
  CHECK(circling > 500);
  CHECK(not_circling > 500);
  CHECK(halts > 0);
}

TEST_CASE("dead-end names round-trip", "[mission][dead_end]") {
  for (auto k : {DeadEndKind::kVanishingField, DeadEndKind::kStalled, DeadEndKind::kInIrons, DeadEndKind::kCircling,
                 DeadEndKind::kUnavoidable}) {
    CHECK(ParseDeadEnd(DeadEndName(k)) == k);
  }
  CHECK_FALSE(ParseDeadEnd(""));
  CHECK_FALSE(ParseDeadEnd("stuck"));
}

}  // namespace
}  // namespace vfleet::mission
