// vfleet-field: the offline field tool. Evaluate, check and plot field trees.
#include <CLI/CLI.hpp>

#include <iostream>

#include "services/field/commands.hpp"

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
      "vfleet-field: evaluate, check and plot vector-field trees (the YAML format of "
      "shared/conventions.md; see deploy/examples/fields/)."};
  app.require_subcommand(1);

  std::string tree;
  auto* eval = app.add_subcommand("eval", "Read 'x y' lines on stdin, print 'fx fy' (%.17g) per line");
  eval->add_option("TREE", tree, "Field tree file (YAML or JSON)")->required();

  auto* check = app.add_subcommand("check", "Validate a tree and print its canonical form (exit 2 on errors)");
  check->add_option("TREE", tree, "Field tree file")->required();

  vfleet::field_cli::PlotOptions plot;
  std::vector<double> extent;
  std::vector<std::string> streams;
  auto* plot_cmd = app.add_subcommand("plot", "Quiver plot of a tree (arrows normalised, magnitude by colour)");
  plot_cmd->add_option("TREE", plot.tree_path, "Field tree file")->required();
  plot_cmd->add_option("-o,--output", plot.output_path, "Output file, .png or .svg")->required();
  plot_cmd->add_option("--extent", extent, "xmin,xmax,ymin,ymax in metres (default -10,10,-10,10)")
      ->delimiter(',')
      ->expected(4);
  plot_cmd->add_option("--grid", plot.grid, "Arrows per side (default 25)")->check(CLI::Range(2, 400));
  plot_cmd->add_option("--stream", streams, "Streamline start points x,y (repeatable)");
  plot_cmd->add_option("--title", plot.title, "Plot title (default: file name and tree)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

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
  } catch (const std::exception& e) {
    std::cerr << "vfleet-field: " << e.what() << '\n';
    return 1;
  }
  return 2;
}
