#include "services/field/sim_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "common/core/angles.hpp"
#include "common/core/decimal.hpp"
#include "common/field/yaml_codec.hpp"
#include "common/vehicle/closed_loop.hpp"
#include "services/field/commands.hpp"
#include "services/field/track_plot.hpp"

namespace vfleet::field_cli {
namespace {

// Exactly `n` finite numbers separated by commas, spaces allowed around each; nothing else.
// Strict on purpose: "1,2" for a pose or "90 5" for a wind is a typo, not a default.
bool ParseNumbers(const std::string& text, std::size_t n, std::vector<double>& out) {
  out.clear();
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    std::string_view item(text.data() + from, comma - from);
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
    const std::optional<double> v = ParseDecimal(item);
    if (!v) return false;
    out.push_back(*v);
    if (comma == text.size()) break;
    from = comma + 1;
  }
  return out.size() == n;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// SimulateClosedLoop names its inputs by their C++ names; the user typed options.
std::string OptionFor(const std::string& where) {
  if (where == "duration_s") return "--duration";
  if (where == "sample_period_s") return "--period";
  if (where == "start") return "--start";
  if (where == "wind") return "--wind";
  if (where == "current_mps") return "--current";
  if (where == "gusts.speed_std_mps") return "--gust";
  return where;  // options this command does not expose (fixed here), named as in the library
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string Fixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

constexpr const char* kCsvHeader =
    "t_s,x_m,y_m,heading_deg,speed_mps,desired_heading_deg,field_x,field_y,"
    "rudder_deg,sheet_deg,sail_deg,thrust_n,steering_deg,wind_from_deg,wind_speed_mps";

double HeadingDeg(double rad) { return RadToDeg(WrapPi(rad)); }

// Returns false if the file could not be opened or written (every write is checked at close).
bool WriteCsv(const std::string& path, const std::vector<vehicle::TrackSample>& track) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fprintf(f, "%s\n", kCsvHeader);
  for (const auto& s : track) {
    std::fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                 s.t_s, s.x_m, s.y_m, HeadingDeg(s.heading_rad), s.speed_mps,
                 HeadingDeg(s.desired_heading_rad), s.field_x, s.field_y, RadToDeg(s.rudder_rad),
                 RadToDeg(s.sheet_rad), RadToDeg(s.sail_rad), s.thrust_n, RadToDeg(s.steering_rad),
                 HeadingDeg(s.wind_from_rad), s.wind_speed_mps);
  }
  const bool write_failed = std::ferror(f) != 0;
  return (std::fclose(f) == 0) && !write_failed;
}

double DistanceTravelled(const std::vector<vehicle::TrackSample>& track) {
  double d = 0.0;
  for (std::size_t i = 1; i < track.size(); ++i) {
    d += std::hypot(track[i].x_m - track[i - 1].x_m, track[i].y_m - track[i - 1].y_m);
  }
  return d;
}

// Everything the closed loop needs, from the typed options; messages name the option.
struct Parsed {
  vehicle::VesselKind kind = vehicle::VesselKind::kMotorboat;
  vehicle::Pose start;
  std::optional<vehicle::Wind> wind;
  vehicle::Environment environment;
  vehicle::SimOptions options;
};

bool ParseArgs(const SimArgs& a, Parsed& p, std::ostream& err) {
  const auto fail = [&](const std::string& message) {
    err << message << '\n';
    return false;
  };
  const auto kind = vehicle::ParseVesselKind(a.boat);
  if (!kind) return fail("--boat: expected sailboat or motorboat, got '" + a.boat + "'");
  p.kind = *kind;

  std::vector<double> v;
  if (!ParseNumbers(a.start, 3, v)) {
    return fail("--start: expected x,y,heading_deg (three finite numbers: metres east, metres "
                "north, degrees CCW from east), got '" + a.start + "'");
  }
  p.start = {v[0], v[1], WrapPi(DegToRad(v[2]))};

  if (a.wind) {
    if (!ParseNumbers(*a.wind, 2, v)) {
      return fail("--wind: expected from_deg,speed_mps (the direction the wind blows FROM, degrees "
                  "CCW from east, and its speed), got '" + *a.wind + "'");
    }
    if (!(v[1] >= 0.0 && v[1] <= vehicle::kStrongestWindMps)) {
      return fail("--wind: the speed must be in [0, " + Num(vehicle::kStrongestWindMps) + "] m/s, got " + Num(v[1]));
    }
    p.wind = vehicle::Wind{WrapPi(DegToRad(v[0])), v[1]};
    p.environment.wind = *p.wind;
  }
  // Defaulting the wind would give a sailboat that sits still for the whole run and a CSV
  // that looks like a controller bug; say what is missing instead.
  if (p.kind == vehicle::VesselKind::kSailboat && !p.wind) {
    return fail("--wind is required for a sailboat: it cannot move without wind (e.g. --wind 90,5 "
                "for 5 m/s from the north)");
  }
  if (p.kind == vehicle::VesselKind::kSailboat && !(p.wind->speed_mps > 0.0)) {
    return fail("--wind: a sailboat needs a wind speed > 0, got " + Num(p.wind->speed_mps));
  }

  if (a.current) {
    if (!ParseNumbers(*a.current, 2, v)) {
      return fail("--current: expected x,y (the water's velocity east and north, m/s), got '" +
                  *a.current + "'");
    }
    p.environment.current_mps = {v[0], v[1]};
  }
  p.environment.gusts.speed_std_mps = a.gust_speed_std_mps;
  p.environment.gusts.seed = a.seed;

  // The loop records every round(period / 0.1 s) ticks; refuse a period it would silently
  // round, so that the rows come exactly as often as asked.
  const double ticks = a.sample_period_s / kSimControlPeriodS;
  if (std::isfinite(ticks) && ticks > 0.0 &&
      (std::round(ticks) < 1.0 || std::abs(ticks - std::round(ticks)) > 1e-6 * ticks)) {
    return fail("--period: must be a whole multiple of the " + Num(kSimControlPeriodS) +
                " s control period, got " + Num(a.sample_period_s));
  }
  p.options.duration_s = a.duration_s;
  p.options.sample_period_s = a.sample_period_s;
  p.options.control_period_s = kSimControlPeriodS;

  if (!a.plot_path.empty() && !EndsWith(a.plot_path, ".png") && !EndsWith(a.plot_path, ".svg")) {
    return fail("--plot: the file must end in .png or .svg, got '" + a.plot_path + "'");
  }
  if (a.extent) {
    if (a.plot_path.empty()) return fail("--extent: only meaningful with --plot");
    const plot::Extent& e = *a.extent;
    if (!(std::isfinite(e.xmin) && std::isfinite(e.xmax) && std::isfinite(e.ymin) &&
          std::isfinite(e.ymax) && e.Valid())) {
      return fail("--extent: need finite xmin < xmax and ymin < ymax");
    }
  }
  return true;
}

}  // namespace

int Sim(const SimArgs& args, std::ostream& err) {
  Parsed p;
  if (!ParseArgs(args, p, err)) return 2;
  std::optional<field::Field> f;
  if (!LoadField(args.tree_path, err, f)) return 2;

  const vehicle::BoatSetup setup = vehicle::DefaultBoatSetup(p.kind);
  if (const auto* sail = std::get_if<vehicle::SailboatSetup>(&setup)) {
    // closed_loop.hpp: a sailboat at rest pointing into the no-go zone stays in irons.
    const double off_wind = std::abs(WrapPi(p.start.heading_rad - p.wind->from_rad));
    if (off_wind < sail->controller.no_go_half_angle_rad) {
      err << "warning: --start heading is " << Fixed(RadToDeg(off_wind), 0)
          << " deg off the wind's from-direction, inside the no-go zone: a sailboat starting at "
             "rest there may stay in irons\n";
    }
  }

  Result<std::vector<vehicle::TrackSample>> track =
      vehicle::SimulateClosedLoop(*f, setup, p.start, p.environment, p.options);
  if (!track) {
    for (const auto& e : track.errors()) err << OptionFor(e.where) << ": " << e.message << '\n';
    return 2;
  }

  if (!WriteCsv(args.output_path, *track)) {
    err << "-o: cannot write " << args.output_path << '\n';
    return 1;
  }

  if (!args.plot_path.empty()) {
    TrackPlotOptions o;
    o.path = args.plot_path;
    o.extent = args.extent;
    o.title = std::string(vehicle::KindName(p.kind)) + " on " + BaseName(args.tree_path) + ": " +
              field::PrintFieldYamlFlow(f->spec());
    o.track_label = std::string(vehicle::KindName(p.kind)) + " track, " +
                    Fixed(track->back().t_s, 0) + " s";
    o.wind = p.wind;
    o.gust_speed_std_mps = p.environment.gusts.speed_std_mps;
    // The background shows what the boat saw at the start: live nodes with the mean wind.
    o.live.has_wind = true;
    o.live.wind_from_rad = p.environment.wind.from_rad;
    std::string error;
    try {
      if (!PlotTrack(*f, *track, o, error)) {
        err << "--plot: " << error << '\n';
        return 1;
      }
    } catch (const std::exception& e) {
      err << "--plot: " << e.what() << '\n';
      return 1;
    }
  }

  // A boat steers by no vector that is not finite (it holds its heading without way on): said,
  // since the track alone would look like a boat that stopped for no reason.
  const auto overflow = std::find_if(track->begin(), track->end(), [](const vehicle::TrackSample& r) {
    return !std::isfinite(r.field_x) || !std::isfinite(r.field_y);
  });
  if (overflow != track->end()) {
    err << "warning: the field is not finite at t = " << Num(overflow->t_s) << " s, (" << Fixed(overflow->x_m, 1)
        << ", " << Fixed(overflow->y_m, 1) << ") m (" << overflow->field_x << " " << overflow->field_y
        << "): its parameters overflow the range of doubles there, and the boat has no direction to steer by\n";
  }
  const vehicle::TrackSample& last = track->back();
  err << "vfleet-field sim: " << track->size() << " samples (t = 0 to " << Num(last.t_s)
      << " s) written to " << args.output_path
      << (args.plot_path.empty() ? "" : ", plot " + args.plot_path) << "; final position ("
      << Fixed(last.x_m, 1) << ", " << Fixed(last.y_m, 1) << ") m, heading "
      << Fixed(HeadingDeg(last.heading_rad), 0) << " deg, speed " << Fixed(last.speed_mps, 2)
      << " m/s; distance travelled " << Fixed(DistanceTravelled(*track), 1) << " m\n";
  return 0;
}

}  // namespace vfleet::field_cli
