#pragma once
// The subcommands of vfleet-field. Each returns the process exit code (0 ok, 1 runtime failure,
// 2 bad usage or invalid input) and writes its diagnostics to `err`.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "common/field/field.hpp"
#include "common/plot/canvas.hpp"

namespace vfleet::field_cli {

// Shared by the subcommands: loads and compiles a tree file; on failure prints its errors to
// `err` and returns false (the caller exits 2).
bool LoadField(const std::string& path, std::ostream& err, std::optional<field::Field>& out);
// "dir/tree.yaml" -> "tree.yaml", for plot titles.
std::string BaseName(const std::string& path);

// Reads "x y" lines from `in`, writes "fx fy" lines (%.17g) to stdout. Blank lines are skipped;
// any other malformed line stops the run with its line number (exit 2).
int Eval(const std::string& tree_path, std::istream& in, std::ostream& err);

// Validates the tree and prints its canonical form (exit 0), or the errors (exit 2).
int Check(const std::string& tree_path, std::ostream& out, std::ostream& err);

struct PlotOptions {
  std::string tree_path;
  std::string output_path;
  plot::Extent extent;
  int grid = 25;
  std::vector<Eigen::Vector2d> stream_starts;
  std::string title;  // default: the file name and the tree in flow style
};
int Plot(const PlotOptions& options, std::ostream& err);

}  // namespace vfleet::field_cli
