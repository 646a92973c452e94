#pragma once
// Each kind's factories, for vessel.cpp's dispatch (the one place that names both kinds).

#include <memory>

#include "common/vehicle/vessel.hpp"

namespace vfleet::vehicle {

std::unique_ptr<Hull> MakeSailboatHull(const SailboatSetup& setup, const HullState& start, const Environment& env,
                                       double start_time_s);
std::unique_ptr<Helm> MakeSailboatHelm(const SailboatSetup& setup);
std::unique_ptr<Hull> MakeMotorboatHull(const MotorboatSetup& setup, const HullState& start, const Environment& env,
                                        double start_time_s);
std::unique_ptr<Helm> MakeMotorboatHelm(const MotorboatSetup& setup);

}  // namespace vfleet::vehicle
