// vfleet-field: the offline field tool. Evaluate, check and plot field trees.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdlib>
#include <iostream>

#include "services/field/commands.hpp"
#include "services/field/sim_command.hpp"
#include "services/common/command_line.hpp"

namespace {

// "a,b" -> point; CLI11 hands over one string per --stream value.
bool ParsePair(const std::string& text, Eigen::Vector2d& out) {
  double x = 0, y = 0;
  char comma = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%lf %c %lf %c", &x, &comma, &y, &extra) != 3 || comma != ',') return false;
  out = {x, y};
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "vfleet-field: evaluate, check, plot and simulate vector-field trees (the YAML format of "
      "docs/conventions.md; see deploy/examples/fields/)."};
  app.require_subcommand(1);

  std::string tree;
  auto* eval = app.add_subcommand(
      "eval",
      "Read 'x y' lines on stdin, print 'fx fy' (%.17g) per line (exit 1 if the field is not finite at "
      "a point: its parameters overflow doubles there)");
  eval->add_option("TREE", tree, "Field tree file (YAML or JSON)")->required();

  auto* check = app.add_subcommand("check", "Validate a tree and print its canonical form (exit 2 on errors)");
  check->add_option("TREE", tree, "Field tree file")->required();

  vfleet::field_cli::PlotOptions plot;
  std::vector<double> extent;
  std::vector<std::string> streams;
  auto* plot_cmd = app.add_subcommand("plot",
                                      "Quiver plot of a tree (arrows normalised, magnitude by colour; exit 1 "
                                      "if the field is not finite at a point evaluated)");
  plot_cmd->add_option("TREE", plot.tree_path, "Field tree file")->required();
  plot_cmd->add_option("-o,--output", plot.output_path, "Output file, .png or .svg")->required();
  plot_cmd->add_option("--extent", extent, "xmin,xmax,ymin,ymax in metres (default -10,10,-10,10)")
      ->delimiter(',')
      ->expected(4);
  plot_cmd->add_option("--grid", plot.grid, "Arrows per side (default 25)")->check(CLI::Range(2, 400));
  plot_cmd->add_option("--stream", streams, "Streamline start points x,y (repeatable)");
  plot_cmd->add_option("--title", plot.title, "Plot title (default: file name and tree)");

  vfleet::field_cli::SimArgs sim;
  std::string sim_wind, sim_current;
  std::vector<double> sim_extent;
  auto* sim_cmd = app.add_subcommand(
      "sim", "Run one boat's closed loop on a tree offline: track as CSV, optionally plotted");
  sim_cmd->add_option("TREE", sim.tree_path, "Field tree file")->required();
  sim_cmd->add_option("--boat", sim.boat, "Boat model: sailboat or motorboat")->required();
  sim_cmd->add_option("--start", sim.start,
                      "Start pose x,y,heading_deg: metres east and north, heading in degrees CCW "
                      "from east; the boat starts at rest")
      ->required();
  auto* wind_opt = sim_cmd->add_option(
      "--wind", sim_wind,
      "True wind from_deg,speed_mps: the direction it blows FROM (degrees CCW from east) and "
      "its speed (at most 40 m/s). Required for a sailboat; a motorboat ignores it (live field nodes read it)");
  auto* current_opt =
      sim_cmd->add_option("--current", sim_current,
                          "Water current x,y in m/s, east and north, at most 10 m/s (default 0,0)");
  sim_cmd->add_option("--gust", sim.gust_speed_std_mps,
                      "Gusts: standard deviation of the wind speed in m/s, at most 40 (default 0, a steady wind)");
  // The check: CLI11 would otherwise wrap "-1" into a huge unsigned seed, and take one beyond
  // 64 bits for the largest.
  sim_cmd->add_option("--seed", sim.seed, "Seed of the gusts (default 1): same seed, same track")
      ->check([](const std::string& s) {
        const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
        errno = 0;
        if (digits && (std::strtoull(s.c_str(), nullptr, 10), errno != ERANGE)) return std::string();
        return "must be a whole number in [0, 18446744073709551615], got " + s;
      });
  sim_cmd->add_option("--duration", sim.duration_s, "Simulated time in s (default 600)");
  sim_cmd->add_option("--period", sim.sample_period_s,
                      "Time between CSV rows in s, a multiple of the 0.1 s control period (default 0.5)");
  sim_cmd->add_option("-o,--output", sim.output_path, "Track CSV file (columns: see below)")->required();
  sim_cmd->add_option("--plot", sim.plot_path, "Also plot the track over the field: .png or .svg");
  sim_cmd->add_option("--extent", sim_extent,
                      "Plot extent xmin,xmax,ymin,ymax in metres (default: the track's bounding "
                      "box with a margin, made square)")
      ->delimiter(',')
      ->expected(4);
  sim_cmd->footer(
      "CSV columns: t_s,x_m,y_m,heading_deg,speed_mps,desired_heading_deg,field_x,field_y,\n"
      "  rudder_deg,sheet_deg,sail_deg,thrust_n,steering_deg,wind_from_deg,wind_speed_mps\n"
      "Headings and wind_from_deg in degrees CCW from east, (-180, 180]. rudder_deg > 0 turns the\n"
      "sailboat clockwise (Jaulin's sign), steering_deg > 0 turns the motorboat counter-clockwise.\n"
      "Columns that do not apply to the boat are 0. One summary line goes to stderr at the end.\n"
      "Example: vfleet-field sim deploy/examples/sim/upwind-beat.yaml --boat sailboat \\\n"
      "  --start -20,0,0 --wind 90,5 --duration 240 -o track.csv --plot track.png\n"
      "More, with the commands that draw them: deploy/examples/sim/.");

  if (const auto exit_status = vfleet::service::ParseCommandLine(app, argc, argv)) return *exit_status;

  try {
    if (*eval) return vfleet::field_cli::Eval(tree, std::cin, std::cerr);
    if (*check) return vfleet::field_cli::Check(tree, std::cout, std::cerr);
    if (*plot_cmd) {
      if (!extent.empty()) plot.extent = {extent[0], extent[1], extent[2], extent[3]};
      for (const auto& s : streams) {
        Eigen::Vector2d p;
        if (!ParsePair(s, p)) {
          std::cerr << "--stream: expected x,y, got '" << s << "'\n";
          return 2;
        }
        plot.stream_starts.push_back(p);
      }
      return vfleet::field_cli::Plot(plot, std::cerr);
    }
    if (*sim_cmd) {
      if (wind_opt->count() > 0) sim.wind = sim_wind;
      if (current_opt->count() > 0) sim.current = sim_current;
      if (!sim_extent.empty()) {
        sim.extent = vfleet::plot::Extent{sim_extent[0], sim_extent[1], sim_extent[2], sim_extent[3]};
      }
      return vfleet::field_cli::Sim(sim, std::cerr);
    }
  } catch (const std::exception& e) {
    std::cerr << "vfleet-field: " << e.what() << '\n';
    return 1;
  }
  return 2;
}
