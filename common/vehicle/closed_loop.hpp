#pragma once
// The paper's four-step loop (section 3) run offline for one boat: at every control tick the
// boat's position goes into the field (step 3), the field vector into the low-level controller
// (step 4), its command into the boat model for one control period. Step 2 (the high-level
// controller changing the field) is not part of it: the field is fixed for the whole run.
// Live nodes see the true wind at the boat (an ideal wind sensor) and no contacts.
// Deterministic and free of I/O: the same inputs give a bit-identical track.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "common/core/result.hpp"
#include "common/field/field.hpp"
#include "common/vehicle/vessel.hpp"

namespace vfleet::vehicle {

// A sailboat started at rest pointing into the wind stays there, in irons: its sail flaps, and
// at zero speed the rudder has no grip (docs/models.md §1.2). Start it off the wind.
struct Pose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

struct SimOptions {
  double duration_s = 600.0;
  double control_period_s = 0.1;  // one field evaluation and controller update per period
  // A sample is recorded every round(sample_period / control_period) ticks (at least every
  // tick), from t = 0 to the last tick at or before duration_s.
  double sample_period_s = 0.5;
  double initial_speed_mps = 0.0;  // forward speed at t = 0 (the boat starts at rest by default)
};

// One row of a track. Fields that do not apply to the boat's kind are 0.
struct TrackSample {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;          // wrapped to (-pi, pi]
  double speed_mps = 0.0;            // forward speed through the water (v, or surge u)
  double desired_heading_rad = 0.0;  // the controller's set-point
  double field_x = 0.0;              // the field vector at the boat
  double field_y = 0.0;
  double rudder_rad = 0.0;     // sailboat, positive turns clockwise
  double sheet_rad = 0.0;      // sailboat, delta_s^max commanded
  double sail_rad = 0.0;       // sailboat, delta_s the sail actually takes
  double thrust_n = 0.0;       // motorboat
  double steering_rad = 0.0;   // motorboat, positive turns counter-clockwise
  double wind_from_rad = 0.0;  // true wind at the boat at t_s (gusts included)
  double wind_speed_mps = 0.0;
};

// Runs the loop. Returns the samples, or errors (each naming its option, e.g. "duration_s")
// for options that are not finite or out of range (they come from command lines and files).
// Invalid model or controller parameters are programming errors: std::invalid_argument.
// The sample the commands were computed from and the commands themselves share a row: row k
// shows the state at t_k and what the controller did about it.
Result<std::vector<TrackSample>> SimulateClosedLoop(const field::Field& field,
                                                    const BoatSetup& boat, const Pose& start,
                                                    const Environment& environment,
                                                    const SimOptions& options);

}  // namespace vfleet::vehicle
