#pragma once
// Dead ends of a field-following boat, told from its own motion step by step: where the sum of
// attractions and repulsions leaves it nowhere to go, the paper's fields give no warning. A boat
// reports what this finds (an event, its status) and a mission can name the escape with the
// condition dead_end {kind, for_s} (mission_spec.hpp). Pure logic, one detector per boat.
//
//  vanishing_field  the field's magnitude under 0.02 for 10 s: a balance point (for a field of
//                   repulsions about a place to hold, that is the design, not a fault)
//  stalled          under 0.2 m/s for 10 s although the field is not vanishing: the boat
//                   pushes against a balance of its own fields (the heading's swing meanwhile is
//                   reported)
//  in_irons         a sailboat heading within the no-go half angle of the wind's direction,
//                   making under 0.3 m/s ahead (or going astern) for 10 s (a tack of the
//                   sailboat model crosses the no-go zone slowly too, but in 6 s or so); a wind
//                   under 0.5 m/s has no direction to be head to: a becalmed boat is stalled
//  circling         two full turns one way within 120 s while never more than 40 m from where
//                   it was at their start: a local minimum circled (loitering on a circle of
//                   more than ~11 m radius at 1.2 m/s does not turn that fast)
//  unavoidable      a contact closing that will pass nearer than the two hulls' sizes within
//                   3 s: a 1-2 m/s boat turning at its best gets 2-3 m aside in that time, so
//                   it cannot count on avoiding it any more (5 s proved too early: two
//                   motorboats head on still got 2.5 m apart from there)
// Judged only while the boat steers by a field (not halted, not stopped by its mission).

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "common/field/node.hpp"

namespace vfleet::mission {

enum class DeadEndKind { kNone, kVanishingField, kStalled, kInIrons, kCircling, kUnavoidable };

// "vanishing_field", "stalled", "in_irons", "circling", "unavoidable" ("" for kNone).
std::string_view DeadEndName(DeadEndKind kind) noexcept;
std::optional<DeadEndKind> ParseDeadEnd(std::string_view name) noexcept;
// The names, comma separated, for error messages.
std::string_view DeadEndNames() noexcept;

struct DeadEndInput {
  double t_s = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // over ground
  double heading_rad = 0;
  Eigen::Vector2d field = Eigen::Vector2d::Zero();     // what the boat steered by
  bool steering = true;       // false: halted, stopped by the mission, idle
  bool sailboat = false;
  bool has_wind = false;
  double wind_from_rad = 0;
  double wind_speed_mps = 0;
  double own_radius_m = 1;
  // The contacts as the field sees them (a view, as field::EvalContext's: no copy per step), and
  // their names, asked for only when one is reported.
  const field::LiveContact* contacts = nullptr;
  std::size_t contact_count = 0;
  std::function<std::string(std::size_t)> contact_name;
};

struct DeadEnd {
  DeadEndKind kind = DeadEndKind::kNone;
  double since_s = 0;   // when it began
  std::string detail;   // e.g. "0.04 m/s for 10.0 s, heading swinging over 84 deg"
  std::string other;    // unavoidable: the contact
};

class DeadEndDetector {
 public:
  // The state after this step. `changed` says that the kind differs from the step before.
  struct Result {
    DeadEnd now;
    bool changed = false;
  };
  Result Update(const DeadEndInput& in);
  const DeadEnd& current() const noexcept { return current_; }
  // Forgets the motion so far (a new phase steers by a new field): the dead end in force stays
  // until the next Update judges afresh.
  void Forget() { Clear(); }

 private:
  DeadEnd Judge(const DeadEndInput& in);
  void Clear();
  // Whether some sample of the window is a full kCirclingTurnsRad of turning from the newest, by
  // the running extremes below: the circling test's scan of the whole window runs only then.
  bool MayHaveCircled() const;

  struct Sample {
    double t_s;
    Eigen::Vector2d position;
    double speed;
    double forward;  // along the heading (negative: going astern)
    double heading_rad;
    double field_norm;
    // The heading change from the sample before it (0 for the first): computed once, since the
    // circling test sums them over the whole window at every step.
    double turn_rad;
    double total_turn_rad;  // turn_rad summed from the window's first sample since it was cleared
    std::uint64_t seq;
  };
  std::deque<Sample> window_;  // the last 120 s of steering
  // The least and greatest total_turn_rad of the window (monotonic queues: the front is the
  // extreme, O(1) a step), so that a boat that is not turning round costs no scan.
  struct Total {
    std::uint64_t seq;
    double total_turn_rad;
  };
  std::deque<Total> least_total_, greatest_total_;
  std::uint64_t next_seq_ = 0;
  DeadEnd current_;
};

}  // namespace vfleet::mission
