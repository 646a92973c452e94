#pragma once
// The high-level controller (the paper's section 3, step 2): runs a mission's phases, checks
// the current phase's transitions at every tick, and hands the field of the active phase to
// the low-level loop. Pure logic: time, position and contacts come in, a field comes out.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/core/result.hpp"
#include "common/field/field.hpp"
#include "common/mission/geometry.hpp"
#include "common/mission/mission_spec.hpp"

namespace vfleet::mission {

struct ContactView {
  std::string id;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double course_rad = 0;
  double speed_mps = 0;
};

// What the boat knows at one tick.
struct Situation {
  double t_s = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  std::vector<ContactView> contacts;            // other vessels and obstacles (not the boat itself)
  std::vector<std::string> operator_commands;   // received since the previous tick
};

struct Decision {
  const field::Field* field = nullptr;  // the active phase's field; valid until the next Step()
  bool stop_motor = false;
  std::string phase;
  bool phase_changed = false;           // entered `phase` at this tick
  std::vector<std::string> notes;       // e.g. a binding whose contact was unknown
};

class MissionController {
 public:
  // Validates and compiles every phase (CompileMission); refuses the mission whole on error.
  static Result<MissionController> Create(MissionSpec mission);

  // One tick. The first call enters phase 0.
  Decision Step(const Situation& situation);

  const MissionSpec& mission() const noexcept { return mission_; }
  const std::string& phase() const noexcept { return mission_.phases[current_].name; }

 private:
  struct CompiledPhase {
    field::Field field;             // compiled at entry, bindings applied
    std::vector<Polygon> polygons;  // per transition (empty where none)
  };
  MissionController(MissionSpec mission, std::vector<CompiledPhase> phases);

  void Enter(std::size_t phase, const Situation& s, Decision& d);
  bool Holds(const Transition& t, const Polygon& polygon, const Situation& s) const;

  MissionSpec mission_;
  std::vector<CompiledPhase> phases_;
  std::size_t current_ = 0;
  bool started_ = false;
  double entered_at_s_ = 0;
  bool motor_stopped_ = false;  // by a transition's action, within the current phase
};

}  // namespace vfleet::mission
