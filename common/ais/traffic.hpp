#pragma once
// Simulated AIS traffic: a seeded crowd of class A and class B vessels wandering about a centre,
// reporting at ITU-R M.1371's rates, as the NMEA sentences a receiver would put out. It stands in
// for a busy harbour's feed in benchmarks and tests (`vfleet-ais simulate`): the same options
// give the same sentences at the same times, however fast they are read.
//
// Reporting intervals (ITU-R M.1371-5, table 1; every vessel here is under way and turning):
//   class A, under 14 knots: 3 1/3 s; 14 knots and more: 2 s; static and voyage data (type 5): 6 min;
//   class B "CS", over 2 knots: 30 s; static data (type 24, parts A and B): 6 min.
// About 300 sentences a second for 1000 vessels with the default mix.

#include <cstddef>
#include <cstdint>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/core/local_frame.hpp"

namespace vfleet::ais {

struct TrafficOptions {
  std::size_t vessels = 1000;
  std::uint64_t seed = 1;
  double class_b_share = 0.3;  // the rest are class A
  GeoPoint origin{48.38, -4.49};  // the local frame the positions are drawn in
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  double radius_m = 2000.0;  // vessels start inside this circle and turn back to it
  double min_speed_mps = 1.5;
  double max_speed_mps = 12.0;
};

struct TimedSentence {
  double t_s = 0;  // since the start of the traffic
  std::string sentence;
};

class TrafficSimulator {
 public:
  explicit TrafficSimulator(const TrafficOptions& options);

  // Every sentence due in (the previous call's t_s, t_s], in time order.
  std::vector<TimedSentence> Until(double t_s);
  double next_due_s() const noexcept { return due_.top().t_s; }
  std::size_t vessels() const noexcept { return vessels_.size(); }

  // Where vessel i is at t_s (local frame), for tests that check what a receiver made of it.
  Eigen::Vector2d PositionAt(std::size_t i, double t_s) const;
  std::uint32_t MmsiOf(std::size_t i) const noexcept { return vessels_[i].mmsi; }

 private:
  struct Vessel {
    std::uint32_t mmsi = 0;
    bool class_b = false;
    std::string name;
    double length_m = 0;
    double beam_m = 0;
    double speed_mps = 0;
    // Course (radians, counter-clockwise from east) at t0, turning at turn_rad_s; re-drawn at
    // each leg's end, towards the centre once outside the circle.
    Eigen::Vector2d p0 = Eigen::Vector2d::Zero();
    double t0 = 0;
    double course0_rad = 0;
    double turn_rad_s = 0;
  };
  struct Due {
    double t_s;
    std::size_t vessel;
    bool static_report;
    bool operator>(const Due& o) const noexcept {
      return t_s != o.t_s ? t_s > o.t_s : vessel != o.vessel ? vessel > o.vessel : static_report > o.static_report;
    }
  };
  static constexpr double kLegS = 60.0;

  void NewLeg(Vessel& v, double t_s);
  double CourseAt(const Vessel& v, double t_s) const noexcept;
  double PositionInterval(const Vessel& v) const noexcept;
  void Report(Vessel& v, const Due& due, std::vector<TimedSentence>& out);

  TrafficOptions options_;
  LocalFrame frame_;
  std::mt19937_64 random_;
  std::vector<Vessel> vessels_;
  std::priority_queue<Due, std::vector<Due>, std::greater<Due>> due_;
  std::vector<double> leg_end_s_;
  int sequence_ = 0;
  bool channel_b_ = false;
};

}  // namespace vfleet::ais
