#pragma once
// The randomized encounter suite (tests/bench/encounters/): encounters generated from a seed,
// each run on the in-process fleet (the services' own logic, lock-step): the boat alone (the
// unobstructed run), with the paper's reactive avoidance, with the predictive one, and with the
// predictive one without the fleet boats' intent. Not part of the test run: deploy/run-benchmarks.sh runs it.
//
// An encounter: one boat (motorboat or sailboat) follows the line y = 0 eastwards to x = 300 m,
// the wind from any side (for a sailboat, never within 60 deg of dead ahead: a beat is a
// different problem). One to three others meet it: scripted vessels that hold course and speed,
// or other fleet boats (same avoidance as the boat) on lines of their own, each in a crossing
// (from either side), head-on, overtaking or overtaken geometry, aimed at where the boat is
// at some time in its unobstructed run, at up to 1.5 times its speed there.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/scenario/scenario.hpp"

namespace vfleet::bench {

// kPredictiveNoIntent: the predictive missions, but no boat shares its intent (peers are
// predicted along their velocity), to show what the intent adds.
enum class Avoidance { kReactive, kPredictive, kPredictiveNoIntent };
inline constexpr int kAvoidances = 3;
std::string_view AvoidanceName(Avoidance a) noexcept;

// A point of the unobstructed run.
struct TrackPoint {
  double t_s = 0;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
};

struct Other {
  std::string id;
  std::string geometry;       // head-on, crossing-starboard, crossing-port, overtaking, overtaken
  bool fleet_boat = false;    // a boat of the fleet with a mission, not a scripted vessel
  vehicle::VesselKind kind = vehicle::VesselKind::kMotorboat;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // scripted: exact; fleet boat: its line's direction x cruise
  double radius_m = 1;
  double meet_t_s = 0;         // when it meets the boat's unobstructed track
  double speed_ratio = 0;      // its speed over the boat's at that point
};

struct Encounter {
  int index = 0;
  vehicle::VesselKind kind = vehicle::VesselKind::kMotorboat;
  double wind_from_rad = 0;
  double wind_mps = 5;
  std::vector<Other> others;
  // Escape is kinematically possible (the suite's definition, docs in the README): every other
  // vessel no faster than the boat, and at the start farther off than the boat's stopping
  // distance plus its turning diameter.
  bool escapable = false;
  std::string Geometry() const;  // "crossing-port+head-on"
};

// Where the boat sails, and when it has arrived.
inline constexpr double kGoalX = 300.0;
inline constexpr double kBoatLength = 2.0;

// The encounter's world without the others: the unobstructed run.
scenario::Scenario AloneScenario(const Encounter& e, double duration_s);
// The whole encounter, with avoidance `a` on every fleet boat.
scenario::Scenario EncounterScenario(const Encounter& e, Avoidance a, double duration_s);

// Draws encounter `index` of suite `seed`: its boat and wind first (AloneScenario needs only
// those), then, from the unobstructed track, the others.
Encounter DrawBoat(std::uint64_t seed, int index);
void DrawOthers(std::uint64_t seed, Encounter& e, const std::vector<TrackPoint>& alone);

}  // namespace vfleet::bench
