#include "services/field/track_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/core/angles.hpp"

namespace vfleet::field_cli {
namespace {

constexpr plot::Rgb kFieldGrey{0.74, 0.77, 0.81};
constexpr plot::Rgb kStartGreen{0.10, 0.60, 0.20};
constexpr plot::Rgb kWindPurple{0.55, 0.20, 0.65};  // apart from the track colours
constexpr plot::Rgb kText{0.15, 0.15, 0.15};

std::string Format(const char* format, double a, double b = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

// Liang-Barsky: cuts the segment a-b to the extent; false if nothing of it is inside. The
// canvas does not clip polylines, and a track run with --extent may leave the plot area.
bool ClipSegment(const plot::Extent& e, Eigen::Vector2d& a, Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - e.xmin, e.xmax - a.x(), a.y() - e.ymin, e.ymax - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  const Eigen::Vector2d start = a;
  a = start + t0 * d;
  b = start + t1 * d;
  return true;
}

// The polyline's parts inside the extent, each drawn as one stroke so joins stay round.
void ClippedPolyline(plot::Canvas& canvas, const plot::Extent& e,
                     const std::vector<Eigen::Vector2d>& points, plot::Rgb colour, double width) {
  std::vector<Eigen::Vector2d> run;
  const auto flush = [&] {
    canvas.Polyline(run, colour, width);
    run.clear();
  };
  for (std::size_t i = 1; i < points.size(); ++i) {
    Eigen::Vector2d a = points[i - 1], b = points[i];
    if (!ClipSegment(e, a, b)) {
      flush();
      continue;
    }
    if (run.empty() || (run.back() - a).norm() > 1e-9) {
      flush();
      run.push_back(a);
    }
    run.push_back(b);
  }
  flush();
}

// An arrow of length len_m from its tail, with an open head.
void Arrow(plot::Canvas& canvas, const Eigen::Vector2d& tail, double direction_rad, double len_m,
           plot::Rgb colour, double width_px) {
  const Eigen::Vector2d u(std::cos(direction_rad), std::sin(direction_rad));
  const Eigen::Vector2d tip = tail + len_m * u;
  const double head = 0.35 * len_m;
  const auto barb = [&](double side) {
    const double a = direction_rad + kPi + side * DegToRad(25.0);
    return Eigen::Vector2d(tip + head * Eigen::Vector2d(std::cos(a), std::sin(a)));
  };
  canvas.Polyline({tail, tip}, colour, width_px);
  canvas.Polyline({barb(1.0), tip, barb(-1.0)}, colour, width_px);
}

// Canvas::Quiver colours by magnitude in full strength with a colour bar; under a track that
// drowns the track, so the background is drawn here: unit arrows, one light grey.
void LightQuiver(plot::Canvas& canvas, const field::Field& field, const field::EvalContext& live,
                 const plot::Extent& e, int n) {
  const double cw = (e.xmax - e.xmin) / n, ch = (e.ymax - e.ymin) / n;
  const double len = 0.6 * std::min(cw, ch);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p(e.xmin + (i + 0.5) * cw, e.ymin + (j + 0.5) * ch);
      const Eigen::Vector2d v = field.Evaluate(p, live);
      if (!(v.norm() > 0.0) || !v.allFinite()) {
        canvas.Dot(p, kFieldGrey, 1.5);
        continue;
      }
      const double a = std::atan2(v.y(), v.x());
      Arrow(canvas, p - 0.5 * len * Eigen::Vector2d(std::cos(a), std::sin(a)), a, len, kFieldGrey, 1.0);
    }
  }
}

}  // namespace

plot::Extent TrackExtent(const std::vector<vehicle::TrackSample>& track) {
  if (track.empty()) return {};
  double xmin = track[0].x_m, xmax = xmin, ymin = track[0].y_m, ymax = ymin;
  for (const auto& s : track) {
    xmin = std::min(xmin, s.x_m);
    xmax = std::max(xmax, s.x_m);
    ymin = std::min(ymin, s.y_m);
    ymax = std::max(ymax, s.y_m);
  }
  const double side = std::max(xmax - xmin, ymax - ymin);
  const double half = side / 2.0 + std::max(0.1 * side, 10.0);
  const double cx = (xmin + xmax) / 2.0, cy = (ymin + ymax) / 2.0;
  return {cx - half, cx + half, cy - half, cy + half};
}

bool PlotTrack(const field::Field& field, const std::vector<vehicle::TrackSample>& track,
               const TrackPlotOptions& o, std::string& error) {
  const plot::Extent e = o.extent ? *o.extent : TrackExtent(track);
  plot::Canvas canvas(o.path, e, o.title);
  LightQuiver(canvas, field, o.live, e, o.grid);
  canvas.LegendEntry("field direction", kFieldGrey);

  const plot::Rgb track_colour = plot::Palette(0);
  std::vector<Eigen::Vector2d> points;
  points.reserve(track.size());
  for (const auto& s : track) points.emplace_back(s.x_m, s.y_m);
  ClippedPolyline(canvas, e, points, track_colour, 2.2);
  canvas.LegendEntry(o.track_label, track_colour);

  if (!track.empty()) {
    const auto& first = track.front();
    const auto& last = track.back();
    if (e.Contains(points.front())) {
      canvas.Dot(points.front(), kStartGreen, 5.0);
      canvas.Label(points.front(), "start", kText);
    }
    if (e.Contains(points.back())) {
      canvas.Triangle(points.back(), last.heading_rad, track_colour, 11.0);
      canvas.Label(points.back(), Format("end, %.0f s", last.t_s - first.t_s), kText);
    }
  }

  if (o.wind) {
    // An arrow in the top-right corner pointing where the wind blows TO, as a sailor reads a
    // wind arrow on a chart; the legend gives the from-direction in the files' convention.
    const double w = e.xmax - e.xmin, h = e.ymax - e.ymin;
    const double len = 0.09 * std::min(w, h);
    const Eigen::Vector2d centre(e.xmax - 0.08 * w, e.ymax - 0.08 * h);
    const double toward = o.wind->from_rad + kPi;
    const Eigen::Vector2d u(std::cos(toward), std::sin(toward));
    Arrow(canvas, centre - 0.5 * len * u, toward, len, kWindPurple, 3.0);
    canvas.Label(Eigen::Vector2d(e.xmax - 0.15 * w, e.ymax - 0.15 * h), "wind", kWindPurple);
    std::string legend = Format("wind from %.0f\u00b0 (CCW from east), %.1f m/s",
                                RadToDeg(WrapPi(o.wind->from_rad)), o.wind->speed_mps);
    if (o.gust_speed_std_mps > 0.0) legend += Format(", gusts %.1f m/s (1 sd)", o.gust_speed_std_mps);
    canvas.LegendEntry(legend, kWindPurple);
  }

  if (!canvas.Finish()) {
    error = canvas.error();
    return false;
  }
  return true;
}

}  // namespace vfleet::field_cli
