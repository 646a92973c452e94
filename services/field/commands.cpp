#include "services/field/commands.hpp"

#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <istream>
#include <optional>
#include <ostream>
#include <string>

#include "common/core/decimal.hpp"
#include "common/field/field.hpp"
#include "common/field/yaml_codec.hpp"

namespace vfleet::field_cli {
namespace {

bool IsBlank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

// Parses exactly two finite numbers separated by whitespace.
bool ParsePoint(const std::string& line, double& x, double& y) {
  std::string_view rest(line);
  while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r')) rest.remove_suffix(1);
  while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
  const std::size_t gap = rest.find_first_of(" \t");
  if (gap == std::string_view::npos) return false;
  std::string_view second = rest.substr(gap);
  while (!second.empty() && (second.front() == ' ' || second.front() == '\t')) second.remove_prefix(1);
  const std::optional<double> a = ParseDecimal(rest.substr(0, gap)), b = ParseDecimal(second);
  if (!a || !b) return false;
  x = *a;
  y = *b;
  return true;
}

}  // namespace

bool LoadField(const std::string& path, std::ostream& err, std::optional<field::Field>& out) {
  Result<field::FieldSpec> spec = field::ParseFieldYamlFile(path);
  if (!spec) {
    err << ToString(spec.errors()) << '\n';
    return false;
  }
  Result<field::Field> compiled = field::Compile(*spec);
  if (!compiled) {
    err << ToString(compiled.errors()) << '\n';
    return false;
  }
  out = std::move(compiled).value();
  return true;
}

std::string BaseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

int Eval(const std::string& tree_path, std::istream& in, std::ostream& err) {
  std::optional<field::Field> f;
  if (!LoadField(tree_path, err, f)) return 2;
  std::string line;
  long line_no = 0;
  long not_finite = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (IsBlank(line)) continue;
    double x = 0, y = 0;
    if (!ParsePoint(line, x, y)) {
      std::fflush(stdout);
      err << "stdin line " << line_no << ": expected two finite numbers 'x y', got '" << line << "'\n";
      return 2;
    }
    const field::Vec2 v = f->Evaluate({x, y});
    std::printf("%.17g %.17g\n", v.x(), v.y());
    if (!v.allFinite()) {
      // Every atom is finite everywhere, but products and sums of large parameters can leave
      // the range of doubles: said, so that no one takes "inf" for a value (the line is kept, so
      // that the output still pairs with the input).
      std::fflush(stdout);
      err << "stdin line " << line_no << ": the field at (" << line.substr(0, 80) << ") is not finite ("
          << v.x() << " " << v.y() << "): its parameters overflow the range of doubles there\n";
      ++not_finite;
    }
  }
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    err << "cannot write to standard output\n";
    return 1;
  }
  return not_finite == 0 ? 0 : 1;
}

int Check(const std::string& tree_path, std::ostream& out, std::ostream& err) {
  std::optional<field::Field> f;
  if (!LoadField(tree_path, err, f)) return 2;
  out << field::PrintFieldYaml(f->spec());
  return 0;
}

int Plot(const PlotOptions& o, std::ostream& err) {
  std::optional<field::Field> f;
  if (!LoadField(o.tree_path, err, f)) return 2;
  if (!o.extent.Valid()) {
    err << "--extent: need xmin < xmax and ymin < ymax\n";
    return 2;
  }
  const std::string title =
      o.title.empty() ? BaseName(o.tree_path) + ": " + field::PrintFieldYamlFlow(f->spec()) : o.title;
  try {
    plot::Canvas canvas(o.output_path, o.extent, title);
    // As eval says it: a plot must not pass off a field that overflows for one that vanishes
    // (both draw as dots).
    long not_finite = 0;
    std::optional<Eigen::Vector2d> first_not_finite;
    const plot::VectorFn fn = [&](const Eigen::Vector2d& p) {
      const field::Vec2 v = f->Evaluate(p);
      if (!v.allFinite() && not_finite++ == 0) first_not_finite = p;
      return v;
    };
    canvas.Quiver(fn, o.grid);
    const double diagonal = std::hypot(o.extent.xmax - o.extent.xmin, o.extent.ymax - o.extent.ymin);
    for (const auto& start : o.stream_starts) canvas.Streamline(fn, start, 4.0 * diagonal);
    if (!canvas.Finish()) {
      err << canvas.error() << '\n';
      return 1;
    }
    if (not_finite > 0) {
      err << o.output_path << ": the field is not finite at " << not_finite << " of the points evaluated, the first ("
          << first_not_finite->x() << ", " << first_not_finite->y()
          << "): its parameters overflow the range of doubles there (drawn as dots, as where it vanishes)\n";
      return 1;
    }
  } catch (const std::invalid_argument& e) {
    err << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    err << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace vfleet::field_cli
