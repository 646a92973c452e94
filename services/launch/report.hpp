#pragma once
// The run folder's files: states.csv, contacts.csv, events.jsonl, summary.json, tracks.png.

#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "services/launch/checks.hpp"
#include "services/launch/record.hpp"
#include "services/launch/supervisor.hpp"

namespace vfleet::launch {

struct RunInfo {
  int domain_id = 0;
  double wall_s = 0;
  std::vector<std::string> problems;  // processes that died, timeouts, ...
  struct Process {
    std::string name;
    int exit_code;
    double cpu_s;
    long max_rss_kb;
  };
  std::vector<Process> processes;  // every run of each process (a restarted one appears again)
  std::vector<Fault> faults;        // every death, restarted or not
};

void WriteCsvAndEvents(const Record& record, const std::string& dir);
void WriteSummary(const scenario::Scenario& scenario, const Record& record, const std::vector<CheckResult>& checks,
                  const RunInfo& info, const std::string& path);
// Tracks of boats and obstacles, the checks' areas, collisions; false (with error) on failure.
bool WriteTrackPlot(const scenario::Scenario& scenario, const Record& record, const std::string& path, std::string& error);

}  // namespace vfleet::launch
