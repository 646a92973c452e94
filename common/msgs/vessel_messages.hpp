#pragma once
// A vessel's kind-free records (common/vehicle/vessel.hpp) to and from the messages that carry
// them: field-for-field copies, so the kind-specific mapping stays in each vessel.

#include <cstdint>
#include <string>

#include "common/msgs/messages.hpp"
#include "common/vehicle/vessel.hpp"

namespace vfleet::msgs {

inline vehicle::HullState HullStateOf(const VehicleState& s) {
  return {s.x_m, s.y_m, s.heading_rad, s.surge_mps, s.sway_mps, s.yaw_rate_radps};
}

inline void SetHullState(const vehicle::HullState& h, VehicleState& s) {
  s.x_m = h.x_m;
  s.y_m = h.y_m;
  s.heading_rad = h.heading_rad;
  s.surge_mps = h.surge_mps;
  s.sway_mps = h.sway_mps;
  s.yaw_rate_radps = h.yaw_rate_radps;
}

inline vehicle::Actuation ActuationOf(const ActuatorCommand& c) {
  return {c.rudder_rad, c.sheet_rad, c.thrust_n, c.steering_rad, c.motor_on};
}

inline ActuatorCommand CommandOf(const std::string& vehicle_id, std::uint64_t stamp_ns, std::uint64_t step,
                                 const vehicle::Actuation& a) {
  ActuatorCommand c;
  c.vehicle_id = vehicle_id;
  c.stamp_ns = stamp_ns;
  c.step = step;
  c.rudder_rad = a.rudder_rad;
  c.sheet_rad = a.sheet_rad;
  c.thrust_n = a.thrust_n;
  c.steering_rad = a.steering_rad;
  c.motor_on = a.motor_on;
  return c;
}

// The state a command answers, echoed into it (a restarted physics resumes from it).
inline void EchoState(const VehicleState& s, ActuatorCommand& c) {
  c.answered_x_m = s.x_m;
  c.answered_y_m = s.y_m;
  c.answered_heading_rad = s.heading_rad;
  c.answered_surge_mps = s.surge_mps;
  c.answered_sway_mps = s.sway_mps;
  c.answered_yaw_rate_radps = s.yaw_rate_radps;
}

inline vehicle::HullState AnsweredState(const ActuatorCommand& c) {
  return {c.answered_x_m, c.answered_y_m, c.answered_heading_rad, c.answered_surge_mps, c.answered_sway_mps,
          c.answered_yaw_rate_radps};
}

}  // namespace vfleet::msgs
