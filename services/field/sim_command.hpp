#pragma once
// vfleet-field sim: the offline runner. One boat's closed loop (common/vehicle/closed_loop.hpp)
// on a field tree, in one process, written as a CSV track and optionally plotted over the field.
//
// The CSV: one header line, then one row per sample, comma separated, numbers with %.9g:
//   t_s,x_m,y_m,heading_deg,speed_mps,desired_heading_deg,field_x,field_y,
//   rudder_deg,sheet_deg,sail_deg,thrust_n,steering_deg,wind_from_deg,wind_speed_mps
// Headings and the wind's from-direction: degrees CCW from east, wrapped to (-180, 180].
// Actuators keep the models' signs: rudder_deg > 0 turns the sailboat CLOCKWISE (Jaulin's
// convention, docs/models.md), steering_deg > 0 turns the motorboat counter-clockwise; sheet_deg
// is the commanded sheet opening, sail_deg the angle the sail takes. Columns that do not apply to
// the boat are 0. speed_mps is through the water; x, y over ground.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "common/plot/canvas.hpp"

namespace vfleet::field_cli {

// The command line as typed (main.cpp only collects it): the values are parsed and checked here,
// so that every message names the option it is about.
struct SimArgs {
  std::string tree_path;
  std::string boat;                     // "sailboat" or "motorboat"
  std::string start;                    // "x,y,heading_deg"
  std::optional<std::string> wind;      // "from_deg,speed_mps"
  std::optional<std::string> current;   // "x,y" in m/s
  double gust_speed_std_mps = 0.0;
  std::uint64_t seed = 1;
  double duration_s = 600.0;
  double sample_period_s = 0.5;
  std::string output_path;              // the CSV
  std::string plot_path;                // empty: no plot
  std::optional<plot::Extent> extent;   // of the plot
};

// The controller's period: one field evaluation per 0.1 s, fixed so that a track does not
// depend on how often the user wants rows.
inline constexpr double kSimControlPeriodS = 0.1;

// Exit code 0, 1 (the CSV or plot could not be written) or 2 (bad option or tree). Writes only
// to the files and to `err`: the errors, warnings, and one summary line at the end.
int Sim(const SimArgs& args, std::ostream& err);

}  // namespace vfleet::field_cli
