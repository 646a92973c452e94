#pragma once
// The scenario's pass/fail checks, evaluated on what was recorded.

#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "services/launch/record.hpp"

namespace vfleet::launch {

struct CheckResult {
  std::string name;
  bool passed = false;
  std::string detail;
};

std::vector<CheckResult> EvaluateChecks(const scenario::Scenario& scenario, const Record& record);

}  // namespace vfleet::launch
