#pragma once
// "vfleet-ais simulate": a seeded crowd of AIS vessels (common/ais/traffic.hpp) sent as NMEA
// sentences at their real rate, one per UDP datagram, to 127.0.0.1 (where a scenario's
// `ais: {udp_port}` listens), or printed. A stand-in for a harbour's receiver in benchmarks and
// tests. Progress (sentences sent, the rate) goes to stderr every 10 s.

#include <iosfwd>
#include <string>

#include "common/ais/traffic.hpp"

namespace vfleet::ais_cli {

struct SimulateOptions {
  ais::TrafficOptions traffic;
  double duration_s = 0;         // 0: until stopped (SIGINT, SIGTERM)
  std::string udp = "127.0.0.1:10110";
  bool print = false;            // to stdout instead of UDP
  bool paced = true;             // false: the whole duration at once (printing only)
};

int RunSimulate(const SimulateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vfleet::ais_cli
