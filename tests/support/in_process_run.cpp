// vfleet-test-in-process SCENARIO OUT_DIR [DURATION_S]: runs a scenario's fleet in one process on
// the in-process bus (in_process_fleet.hpp) and writes states.csv, contacts.csv and events.jsonl
// as vfleet-launch does. The integration test "in_process" compares them with a run of real
// processes over DDS: lock-step makes both the same, byte for byte, if the in-process bus keeps
// what the services rely on.
#include <cstdlib>
#include <iostream>

#include "services/launch/recorder.hpp"
#include "services/launch/report.hpp"
#include "tests/support/in_process_fleet.hpp"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::cerr << "usage: vfleet-test-in-process SCENARIO OUT_DIR [DURATION_S]\n";
    return 2;
  }
  try {
    vfleet::test::InProcessFleet::Options options;
    if (argc == 4) options.duration_s = std::atof(argv[3]);
    vfleet::test::InProcessFleet fleet(argv[1], options);
    vfleet::launch::Recorder recorder(fleet.Join("launch"), fleet.scenario().BoatIds());
    for (const auto& b : fleet.scenario().boats) recorder.Know(b.id);
    for (const auto& o : fleet.scenario().obstacles) recorder.Know(o.id);
    vfleet::launch::Record record;
    const bool ended = fleet.RunUntil([&] {
      recorder.Take(record, nullptr);
      return record.finished;
    }, std::chrono::hours(24));
    vfleet::launch::WriteCsvAndEvents(record, argv[2]);
    std::cerr << "vfleet-test-in-process: " << record.last_t_s << " s simulated, " << record.states.size()
              << " state rows, " << fleet.physics().stats().late_steps << " late steps\n";
    return ended ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "vfleet-test-in-process: " << e.what() << '\n';
    return 1;
  }
}
