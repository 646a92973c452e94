#pragma once
// The high-level controller (the paper's section 3, step 2): runs a mission's phases, checks
// the current phase's transitions at every tick, and hands the field of the active phase to
// the low-level loop. Pure logic: time, position and contacts come in, a field comes out.
//
// Where it stands (phase, when it was entered, what its bindings computed, a fired stop_motor) is
// a ResumePoint: reported on the boat's status, and given back to a restarted boat's controller
// so that it goes on there instead of at phase 0. A failsafe may take it to another phase of the
// mission for a while (EnterFailsafePhase) and bring it back to the interrupted one.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/core/result.hpp"
#include "common/field/field.hpp"
#include "common/mission/dead_end.hpp"
#include "common/mission/geometry.hpp"
#include "common/mission/mission_spec.hpp"

namespace vfleet::mission {

struct ContactView {
  std::string id;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double course_rad = 0;
  double speed_mps = 0;
  // A fleet boat's intended velocity (field::LiveContact's): the `cpa` condition predicts along it.
  bool has_intent = false;
  Eigen::Vector2d intent = Eigen::Vector2d::Zero();
};

// What the boat knows at one tick.
struct Situation {
  double t_s = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // over ground (for closest approaches)
  std::vector<ContactView> contacts;            // other vessels and obstacles (not the boat itself)
  std::vector<std::string> operator_commands;   // received since the previous tick
  DeadEnd dead_end;                              // what the boat's DeadEndDetector says of it
};

struct Decision {
  const field::Field* field = nullptr;  // the active phase's field; valid until the next Step()
  bool stop_motor = false;
  std::string phase;
  bool phase_changed = false;           // entered `phase` at this tick (or resumed it)
  std::vector<std::string> notes;       // e.g. a binding whose contact was unknown
};

class MissionController {
 public:
  // Validates and compiles every phase (CompileMission); refuses the mission whole on error.
  // A valid `resume` that fits the mission (its phase exists, one value per binding) starts
  // there, its bindings' values as they were; otherwise the first Step enters phase 0.
  static Result<MissionController> Create(MissionSpec mission, const ResumePoint& resume = {});

  // One tick. The first call enters phase 0 (or announces the phase it resumed).
  Decision Step(const Situation& situation);

  // A failsafe's phase (a phase of the mission) replaces the current one until LeaveFailsafePhase;
  // the interrupted phase is kept as it was. False if there is no such phase.
  bool EnterFailsafePhase(const std::string& phase, const Situation& situation, Decision& d);
  // Back to the interrupted phase (resume) or on from the failsafe's phase (!resume).
  void LeaveFailsafePhase(bool resume, Decision& d);
  bool in_failsafe_phase() const noexcept { return interrupted_.has_value(); }

  // Where a restarted controller should go on: the current phase, or the one a failsafe
  // interrupted.
  ResumePoint resume_point() const;
  bool resumed() const noexcept { return resumed_; }

  const MissionSpec& mission() const noexcept { return mission_; }
  const std::string& phase() const noexcept { return mission_.phases[current_].name; }
  std::size_t phase_index() const noexcept { return current_; }

 private:
  struct CompiledPhase {
    field::Field field;             // compiled at entry, bindings applied
    std::vector<Polygon> polygons;  // per transition (empty where none)
  };
  // Where the controller is in its mission.
  struct Place {
    std::size_t phase = 0;
    double entered_at_s = 0;
    std::vector<double> bound;    // the bindings' values, in binding order
    bool motor_stopped = false;   // by a transition's action, within the phase
  };
  MissionController(MissionSpec mission, std::vector<CompiledPhase> phases);

  void Enter(std::size_t phase, const Situation& s, Decision& d);
  // Compiles the phase's tree with `bound` (one value per binding); false if it is refused.
  bool Bind(std::size_t phase, const std::vector<double>& bound, std::string& why);
  bool Holds(const Transition& t, const Polygon& polygon, const Situation& s) const;

  MissionSpec mission_;
  std::vector<CompiledPhase> phases_;
  std::size_t current_ = 0;
  bool started_ = false;
  bool resumed_ = false;         // started from a ResumePoint: the first Step announces it
  double entered_at_s_ = 0;
  std::vector<double> bound_;    // of the current phase
  bool motor_stopped_ = false;   // by a transition's action, within the current phase
  std::optional<Place> interrupted_;  // the phase a failsafe's phase replaced
};

}  // namespace vfleet::mission
