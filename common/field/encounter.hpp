#pragma once
// Two vessels on straight courses: when and how close they pass, and which COLREGs situation
// they are in. Pure kinematics, allocation-free: the predictive live nodes (ops/live.hpp) call
// it at every evaluation, the missions' `cpa` condition once a step.
//
// Angles: radians, counter-clockwise from east (the local frame's convention), so a vessel's
// starboard side is at negative relative bearings.

#include <cmath>

#include "common/core/angles.hpp"
#include "common/field/vec2.hpp"

namespace vfleet::field {

struct Approach {
  double in_s = 0;        // time to the closest approach from now (0: they are opening already)
  double distance_m = 0;  // separation then
};

inline Approach ClosestApproach(const Vec2& own_position, const Vec2& own_velocity, const Vec2& other_position,
                                const Vec2& other_velocity) noexcept {
  const Vec2 r = other_position - own_position;  // where the other is, seen from own
  const Vec2 w = other_velocity - own_velocity;  // how it moves, seen from own
  const double w2 = w.squaredNorm();
  const double t = w2 > 1e-12 ? std::max(0.0, -r.dot(w) / w2) : 0.0;
  return {t, (r + w * t).norm()};
}

// The situation of own vessel towards another, as the steering and sailing rules name it.
enum class Encounter {
  kNone,           // nothing to decide: the other is not under way, or they are opening
  kHeadOn,         // rule 14: reciprocal courses, each ahead of the other: both turn to starboard
  kCrossingGiveWay,  // rule 15: the other on own starboard side: own keeps out of its way
  kCrossingStandOn,  // rule 15/17: the other on own port side: own stands on
  kOvertaking,     // rule 13: own comes up on the other from abaft its beam: own keeps clear
  kOvertaken,      // rule 13/17: the other overtakes own: own stands on
};

// What own vessel knows of itself and of the other for the rules.
struct Vessel {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  double heading_rad = 0;  // where the bow points (a vessel's course when it is barely moving)
  bool sailboat = false;
};

struct PassingRules {
  double head_on_rad = DegToRad(20.0);       // "ahead or nearly ahead", "reciprocal or nearly"
  double abaft_beam_rad = DegToRad(112.5);   // rule 13: 22.5 deg abaft the beam
  double under_way_mps = 0.25;  // slower than this, a contact is an obstacle, not a vessel
};

inline double CourseOf(const Vessel& v, const PassingRules& rules) noexcept {
  return v.velocity.norm() >= rules.under_way_mps ? std::atan2(v.velocity.y(), v.velocity.x()) : v.heading_rad;
}

// Own vessel's situation towards `other` under the power-driven rules 13 to 15.
inline Encounter Classify(const Vessel& own, const Vessel& other, const PassingRules& rules = {}) noexcept {
  if (other.velocity.norm() < rules.under_way_mps) return Encounter::kNone;
  const Vec2 r = other.position - own.position;
  if (r.squaredNorm() == 0.0 || r.dot(other.velocity - own.velocity) >= 0.0) return Encounter::kNone;
  const double own_course = CourseOf(own, rules);
  const double other_course = CourseOf(other, rules);
  const double bearing = WrapPi(std::atan2(r.y(), r.x()) - own_course);              // of the other, from own
  const double back_bearing = WrapPi(std::atan2(-r.y(), -r.x()) - other_course);     // of own, from the other
  if (std::abs(back_bearing) > rules.abaft_beam_rad) return Encounter::kOvertaking;
  if (std::abs(bearing) > rules.abaft_beam_rad) return Encounter::kOvertaken;
  if (std::abs(bearing) <= rules.head_on_rad && std::abs(WrapPi(other_course - own_course + kPi)) <= rules.head_on_rad) {
    return Encounter::kHeadOn;
  }
  return bearing < 0.0 ? Encounter::kCrossingGiveWay : Encounter::kCrossingStandOn;
}

// Rule 12, two sailing vessels, the wind blowing from wind_from_rad: on opposite tacks the one
// with the wind on its port side keeps out of the way; on the same tack, the one to windward.
// True when own vessel gives way.
inline bool SailGivesWay(const Vessel& own, const Vessel& other, double wind_from_rad,
                         const PassingRules& rules = {}) noexcept {
  const bool own_port_tack = WrapPi(wind_from_rad - CourseOf(own, rules)) > 0.0;
  const bool other_port_tack = WrapPi(wind_from_rad - CourseOf(other, rules)) > 0.0;
  if (own_port_tack != other_port_tack) return own_port_tack;
  const Vec2 upwind(std::cos(wind_from_rad), std::sin(wind_from_rad));
  return own.position.dot(upwind) > other.position.dot(upwind);
}

// What own vessel does about another: rules 13 to 15 between power-driven vessels, rule 12
// between sailing vessels when the wind is known, rule 18 (power gives way to sail) between one
// of each, overtaking (rule 13) before all of them.
enum class Duty { kNone, kGiveWay, kStandOn };

inline Duty DutyTowards(const Vessel& own, const Vessel& other, bool has_wind, double wind_from_rad,
                        const PassingRules& rules = {}) noexcept {
  const Encounter e = Classify(own, other, rules);
  switch (e) {
    case Encounter::kNone: return Duty::kNone;
    case Encounter::kOvertaking: return Duty::kGiveWay;
    case Encounter::kOvertaken: return Duty::kStandOn;
    default: break;
  }
  if (own.sailboat && other.sailboat) {
    if (has_wind) return SailGivesWay(own, other, wind_from_rad, rules) ? Duty::kGiveWay : Duty::kStandOn;
  } else if (own.sailboat != other.sailboat) {
    return own.sailboat ? Duty::kStandOn : Duty::kGiveWay;
  }
  return e == Encounter::kCrossingStandOn ? Duty::kStandOn : Duty::kGiveWay;
}

// The side own vessel turns to when it acts: +1 starboard, -1 port. A power-driven vessel turns
// to starboard (rules 14, 15, 17 c); a sailing vessel bears away from the wind, whichever side
// that is, since it cannot luff into the no-go zone.
inline double TurnSide(const Vessel& own, bool has_wind, double wind_from_rad, const PassingRules& rules = {}) noexcept {
  if (!own.sailboat || !has_wind) return 1.0;
  return WrapPi(wind_from_rad - CourseOf(own, rules)) > 0.0 ? 1.0 : -1.0;
}

}  // namespace vfleet::field
