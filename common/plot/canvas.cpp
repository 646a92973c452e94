#include "common/plot/canvas.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace vfleet::plot {
namespace {

constexpr double kMarginLeft = 80, kMarginRight = 40, kMarginTop = 56, kMarginBottom = 56;
constexpr double kColourBarWidth = 110;

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// 1, 2 or 5 times a power of ten, giving about `target` intervals over span.
double NiceStep(double span, double target) {
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return p * (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0);
}

std::string TickText(double v, double step) {
  char buf[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-9 ? 0.0 : v);
  return buf;
}

// `text` with every byte that is not part of a valid UTF-8 sequence replaced by U+FFFD: cairo's
// text functions take UTF-8 only, and a surface given anything else draws nothing more.
std::string ValidUtf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool ok = n > 0 && i + n <= text.size();
    std::uint32_t cp = n == 1 ? c : n == 2 ? (c & 0x1F) : n == 3 ? (c & 0x0F) : (c & 0x07);
    for (std::size_t k = 1; ok && k < n; ++k) {
      const auto cont = static_cast<unsigned char>(text[i + k]);
      ok = (cont & 0xC0) == 0x80;
      cp = (cp << 6) | (cont & 0x3F);
    }
    // No overlong forms, no surrogates, nothing beyond U+10FFFF.
    ok = ok && (n != 2 || cp >= 0x80) && (n != 3 || (cp >= 0x800 && (cp < 0xD800 || cp > 0xDFFF))) &&
         (n != 4 || (cp >= 0x10000 && cp <= 0x10FFFF));
    if (ok) {
      out.append(text, i, n);
      i += n;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

std::string Compact(double v, int digits = 3) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace

struct Canvas::Impl {
  std::string path;
  bool png = true;
  Extent extent;
  std::string title;
  double width, height;
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  double x0 = 0, y0 = 0, scale = 1;  // plot origin in pixels and pixels per metre
  bool has_colour_bar = false;
  double bar_min = 0, bar_max = 1;
  bool bar_log = false;
  // Every magnitude the same to within rounding: one colour and one label, not colours of noise.
  bool bar_constant = false;
  std::vector<std::pair<std::string, Rgb>> legend;
  bool finished = false;

  double Px(double x) const { return x0 + (x - extent.xmin) * scale; }
  double Py(double y) const { return y0 + (extent.ymax - y) * scale; }
  void MoveTo(const Eigen::Vector2d& p) const { cairo_move_to(cr, Px(p.x()), Py(p.y())); }
  void LineTo(const Eigen::Vector2d& p) const { cairo_line_to(cr, Px(p.x()), Py(p.y())); }
  void Colour(Rgb c, double alpha = 1.0) const { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

  void Layout(bool reserve_bar) {
    const double right = kMarginRight + (reserve_bar ? kColourBarWidth : 0.0);
    const double aw = width - kMarginLeft - right;
    const double ah = height - kMarginTop - kMarginBottom;
    const double dx = extent.xmax - extent.xmin, dy = extent.ymax - extent.ymin;
    scale = std::min(aw / dx, ah / dy);
    x0 = kMarginLeft + (aw - dx * scale) / 2.0;
    y0 = kMarginTop + (ah - dy * scale) / 2.0;
  }

  void ClipToPlot() const {
    cairo_rectangle(cr, Px(extent.xmin), Py(extent.ymax), (extent.xmax - extent.xmin) * scale,
                    (extent.ymax - extent.ymin) * scale);
    cairo_clip(cr);
  }

  void Text(double x, double y, const std::string& text, double size, double align_x,
            double align_y, bool bold = false) const {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    const std::string shown = ValidUtf8(text);
    cairo_text_extents_t te;
    cairo_text_extents(cr, shown.c_str(), &te);
    cairo_move_to(cr, x - te.x_bearing - te.width * align_x, y - te.y_bearing - te.height * align_y);
    cairo_show_text(cr, shown.c_str());
  }

  void DrawAxes() const {
    const double left = Px(extent.xmin), right = Px(extent.xmax);
    const double top = Py(extent.ymax), bottom = Py(extent.ymin);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, 1.2);
    cairo_rectangle(cr, left, top, right - left, bottom - top);
    cairo_stroke(cr);
    const double step = NiceStep(std::max(extent.xmax - extent.xmin, extent.ymax - extent.ymin), 8.0);
    cairo_set_line_width(cr, 1.0);
    for (double v = std::ceil(extent.xmin / step) * step; v <= extent.xmax + step * 1e-9; v += step) {
      cairo_move_to(cr, Px(v), bottom);
      cairo_line_to(cr, Px(v), bottom + 5);
      cairo_stroke(cr);
      Text(Px(v), bottom + 8, TickText(v, step), 12, 0.5, 0.0);
    }
    for (double v = std::ceil(extent.ymin / step) * step; v <= extent.ymax + step * 1e-9; v += step) {
      cairo_move_to(cr, left - 5, Py(v));
      cairo_line_to(cr, left, Py(v));
      cairo_stroke(cr);
      Text(left - 8, Py(v), TickText(v, step), 12, 1.0, 0.5);
    }
    Text((left + right) / 2, bottom + 30, "x (m, east)", 13, 0.5, 0.0);
    cairo_save(cr);
    cairo_translate(cr, left - 58, (top + bottom) / 2);
    cairo_rotate(cr, -M_PI / 2);
    Text(0, 0, "y (m, north)", 13, 0.5, 0.5);
    cairo_restore(cr);
    DrawTitle();
  }

  // The title shrinks to fit the width, and is cut with an ellipsis if it still does not fit.
  void DrawTitle() const {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    const double room = width - 20;
    const std::string whole = ValidUtf8(title);
    const auto fits = [&](const std::string& text, double size) {
      cairo_set_font_size(cr, size);
      cairo_text_extents_t te;
      cairo_text_extents(cr, text.c_str(), &te);
      return te.width <= room;
    };
    double size = 15;
    while (size > 10 && !fits(whole, size)) size -= 0.5;
    std::string text = whole;
    if (!fits(text, size)) {
      // The longest start, cut between characters, that fits with an ellipsis: a binary search
      // over the characters' first bytes (a long title is measured a few dozen times, not once
      // per character).
      std::vector<std::size_t> starts;
      for (std::size_t i = 0; i < whole.size(); ++i) {
        if ((static_cast<unsigned char>(whole[i]) & 0xC0) != 0x80) starts.push_back(i);
      }
      std::size_t lo = 0, hi = starts.size();  // a cut at starts[lo] fits (or lo is 0), at starts[hi] not
      while (hi - lo > 1) {
        const std::size_t mid = lo + (hi - lo) / 2;
        (fits(whole.substr(0, starts[mid]) + "...", size) ? lo : hi) = mid;
      }
      text = whole.substr(0, starts.empty() ? 0 : starts[lo]) + "...";
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    Text(width / 2, 16, text, size, 0.5, 0.0, true);
  }

  double BarFraction(double m) const {
    if (bar_constant || bar_max <= bar_min) return 0.5;
    if (bar_log) return (std::log10(m) - std::log10(bar_min)) / (std::log10(bar_max) - std::log10(bar_min));
    return (m - bar_min) / (bar_max - bar_min);
  }

  void DrawColourBar() const {
    if (!has_colour_bar) return;
    const double bx = Px(extent.xmax) + 24, top = Py(extent.ymax), bottom = Py(extent.ymin);
    const double h = bottom - top;
    for (int i = 0; i < 200; ++i) {
      const double t0 = i / 200.0;
      Colour(Ramp(t0));
      cairo_rectangle(cr, bx, bottom - h * (i + 1) / 200.0, 18, h / 200.0 + 0.5);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, bx, top, 18, h);
    cairo_stroke(cr);
    // Enough digits that the labels of a narrow range differ (1e+09 five times says nothing).
    const int digits =
        bar_log || bar_constant
            ? 3
            : std::clamp(3 + static_cast<int>(std::ceil(std::log10(bar_max / (bar_max - bar_min)))), 3, 15);
    for (int i = 0; i <= 4; ++i) {
      if (bar_constant && i != 2) continue;
      const double t = i / 4.0;
      const double m = bar_log ? std::pow(10.0, std::log10(bar_min) + t * (std::log10(bar_max) - std::log10(bar_min)))
                               : bar_min + t * (bar_max - bar_min);
      Text(bx + 24, bottom - h * t, Compact(m, digits), 11, 0.0, 0.5);
    }
    cairo_save(cr);
    cairo_translate(cr, bx + 86, (top + bottom) / 2);
    cairo_rotate(cr, -M_PI / 2);
    Text(0, 0, bar_constant ? "|f| (the same everywhere)" : bar_log ? "|f| (log scale)" : "|f|", 12, 0.5, 0.5);
    cairo_restore(cr);
  }

  void DrawLegend() const {
    double y = Py(extent.ymax) + 10;
    const double x = Px(extent.xmin) + 10;
    for (const auto& [text, colour] : legend) {
      cairo_set_source_rgba(cr, 1, 1, 1, 0.8);
      cairo_rectangle(cr, x - 4, y - 2, 8.0 * static_cast<double>(text.size()) + 34, 18);
      cairo_fill(cr);
      Colour(colour);
      cairo_set_line_width(cr, 3);
      cairo_move_to(cr, x, y + 7);
      cairo_line_to(cr, x + 20, y + 7);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      Text(x + 26, y + 7, text, 12, 0.0, 0.5);
      y += 20;
    }
  }
};

Canvas::Canvas(const std::string& path, const Extent& extent, const std::string& title,
               int width_px, int height_px)
    : impl_(std::make_unique<Impl>()) {
  if (!extent.Valid()) throw std::invalid_argument("plot extent must have xmax > xmin and ymax > ymin");
  Impl& m = *impl_;
  m.path = path;
  m.extent = extent;
  m.title = title;
  m.width = width_px;
  m.height = height_px;
  if (EndsWith(path, ".png")) {
    m.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, height_px);
  } else if (EndsWith(path, ".svg")) {
    m.png = false;
    m.surface = cairo_svg_surface_create(path.c_str(), width_px, height_px);
  } else {
    throw std::invalid_argument("plot file must end in .png or .svg: " + path);
  }
  if (cairo_surface_status(m.surface) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(m.surface));
    cairo_surface_destroy(m.surface);
    throw std::runtime_error("cannot create " + path + ": " + why);
  }
  m.cr = cairo_create(m.surface);
  cairo_set_source_rgb(m.cr, 1, 1, 1);
  cairo_paint(m.cr);
  m.Layout(true);
}

Canvas::~Canvas() {
  if (!impl_->finished) Finish();
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
}

void Canvas::Quiver(const VectorFn& field, int n) {
  Impl& m = *impl_;
  n = std::clamp(n, 2, 400);
  const double cw = (m.extent.xmax - m.extent.xmin) / n, ch = (m.extent.ymax - m.extent.ymin) / n;
  std::vector<Eigen::Vector2d> points, vectors;
  std::vector<double> mags;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p(m.extent.xmin + (i + 0.5) * cw, m.extent.ymin + (j + 0.5) * ch);
      const Eigen::Vector2d v = field(p);
      points.push_back(p);
      vectors.push_back(v);
      mags.push_back(v.allFinite() ? v.norm() : 0.0);
    }
  }
  std::vector<double> positive;
  for (double v : mags) {
    if (v > 0.0) positive.push_back(v);
  }
  // No magnitude anywhere (a zero field, or one not finite at every point): no scale to show.
  m.has_colour_bar = !positive.empty();
  if (!positive.empty()) {
    // Robust range: ignore the extreme 2% so a singular point does not wash out the colours.
    std::sort(positive.begin(), positive.end());
    const auto at = [&](double q) { return positive[static_cast<std::size_t>(q * (positive.size() - 1))]; };
    m.bar_min = at(0.02);
    m.bar_max = at(0.98);
    m.bar_constant = !(m.bar_max - m.bar_min > 1e-9 * m.bar_max);
    if (m.bar_constant) m.bar_max = m.bar_min;
    m.bar_log = !m.bar_constant && m.bar_max / m.bar_min > 50.0;
  }
  cairo_save(m.cr);
  m.ClipToPlot();
  const double len_px = 0.8 * std::min(cw, ch) * m.scale;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double px = m.Px(points[k].x()), py = m.Py(points[k].y());
    if (!(mags[k] > 0.0)) {
      cairo_set_source_rgb(m.cr, 0.5, 0.5, 0.5);
      cairo_arc(m.cr, px, py, 1.5, 0, 2 * M_PI);
      cairo_fill(m.cr);
      continue;
    }
    m.Colour(Ramp(m.BarFraction(std::clamp(mags[k], m.bar_min, m.bar_max))));
    const double ux = vectors[k].x() / mags[k], uy = -vectors[k].y() / mags[k];  // pixel y is down
    const double tx = px + ux * len_px / 2, ty = py + uy * len_px / 2;
    cairo_set_line_width(m.cr, std::max(1.0, len_px / 14));
    cairo_move_to(m.cr, px - ux * len_px / 2, py - uy * len_px / 2);
    cairo_line_to(m.cr, tx, ty);
    cairo_stroke(m.cr);
    const double head = len_px * 0.35;
    cairo_move_to(m.cr, tx, ty);
    cairo_line_to(m.cr, tx - head * (ux * 0.94 - uy * 0.34), ty - head * (uy * 0.94 + ux * 0.34));
    cairo_line_to(m.cr, tx - head * (ux * 0.94 + uy * 0.34), ty - head * (uy * 0.94 - ux * 0.34));
    cairo_close_path(m.cr);
    cairo_fill(m.cr);
  }
  cairo_restore(m.cr);
}

void Canvas::Streamline(const VectorFn& field, const Eigen::Vector2d& start, double max_length_m) {
  Impl& m = *impl_;
  const double h = std::min(m.extent.xmax - m.extent.xmin, m.extent.ymax - m.extent.ymin) / 500.0;
  const auto direction = [&](const Eigen::Vector2d& p, Eigen::Vector2d& out) {
    const Eigen::Vector2d v = field(p);
    const double norm = v.norm();
    if (!(norm > 1e-12) || !std::isfinite(norm)) return false;
    out = v / norm;
    return true;
  };
  std::vector<Eigen::Vector2d> line{start};
  Eigen::Vector2d p = start, k1, k2, k3, k4;
  const auto steps = static_cast<long>(max_length_m / h);
  for (long s = 0; s < steps && m.extent.Contains(p); ++s) {
    if (!direction(p, k1) || !direction(p + 0.5 * h * k1, k2) || !direction(p + 0.5 * h * k2, k3) ||
        !direction(p + h * k3, k4)) {
      break;
    }
    p += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    line.push_back(p);
  }
  cairo_save(m.cr);
  m.ClipToPlot();
  Polyline(line, {0.85, 0.1, 0.1}, 2.2);
  Dot(start, {0.85, 0.1, 0.1}, 4.5);
  cairo_restore(m.cr);
}

void Canvas::Polyline(const std::vector<Eigen::Vector2d>& points, Rgb colour, double width_px,
                      bool closed, bool dashed) {
  if (points.size() < 2) return;
  Impl& m = *impl_;
  m.Colour(colour);
  cairo_set_line_width(m.cr, width_px);
  cairo_set_line_join(m.cr, CAIRO_LINE_JOIN_ROUND);
  const double dash[] = {8.0, 5.0};
  cairo_set_dash(m.cr, dash, dashed ? 2 : 0, 0);
  m.MoveTo(points[0]);
  for (std::size_t i = 1; i < points.size(); ++i) m.LineTo(points[i]);
  if (closed) cairo_close_path(m.cr);
  cairo_stroke(m.cr);
  cairo_set_dash(m.cr, nullptr, 0, 0);
}

void Canvas::Circle(const Eigen::Vector2d& centre, double radius_m, Rgb colour, double width_px,
                    bool filled) {
  Impl& m = *impl_;
  cairo_new_sub_path(m.cr);
  cairo_arc(m.cr, m.Px(centre.x()), m.Py(centre.y()), radius_m * m.scale, 0, 2 * M_PI);
  m.Colour(colour, filled ? 0.25 : 1.0);
  if (filled) {
    cairo_fill_preserve(m.cr);
    m.Colour(colour);
  }
  cairo_set_line_width(m.cr, width_px);
  cairo_stroke(m.cr);
}

void Canvas::Dot(const Eigen::Vector2d& p, Rgb colour, double radius_px) {
  Impl& m = *impl_;
  m.Colour(colour);
  cairo_new_sub_path(m.cr);
  cairo_arc(m.cr, m.Px(p.x()), m.Py(p.y()), radius_px, 0, 2 * M_PI);
  cairo_fill(m.cr);
}

void Canvas::Triangle(const Eigen::Vector2d& p, double heading_rad, Rgb colour, double size_px) {
  Impl& m = *impl_;
  const double c = std::cos(heading_rad), s = -std::sin(heading_rad);  // pixel y is down
  const double x = m.Px(p.x()), y = m.Py(p.y());
  m.Colour(colour);
  cairo_move_to(m.cr, x + c * size_px, y + s * size_px);
  cairo_line_to(m.cr, x - c * size_px * 0.6 - s * size_px * 0.5, y - s * size_px * 0.6 + c * size_px * 0.5);
  cairo_line_to(m.cr, x - c * size_px * 0.6 + s * size_px * 0.5, y - s * size_px * 0.6 - c * size_px * 0.5);
  cairo_close_path(m.cr);
  cairo_fill_preserve(m.cr);
  cairo_set_source_rgb(m.cr, 0, 0, 0);
  cairo_set_line_width(m.cr, 1);
  cairo_stroke(m.cr);
}

void Canvas::Label(const Eigen::Vector2d& p, const std::string& text, Rgb colour) {
  Impl& m = *impl_;
  m.Colour(colour);
  m.Text(m.Px(p.x()) + 6, m.Py(p.y()) - 6, text, 12, 0.0, 1.0);
}

void Canvas::LegendEntry(const std::string& text, Rgb colour) { impl_->legend.emplace_back(text, colour); }

bool Canvas::Finish() {
  Impl& m = *impl_;
  if (m.finished) return error_.empty();
  m.finished = true;
  m.DrawAxes();
  m.DrawColourBar();
  m.DrawLegend();
  cairo_surface_flush(m.surface);
  cairo_status_t status = CAIRO_STATUS_SUCCESS;
  if (m.png) {
    status = cairo_surface_write_to_png(m.surface, m.path.c_str());
  } else {
    cairo_surface_finish(m.surface);
    status = cairo_surface_status(m.surface);
  }
  if (status != CAIRO_STATUS_SUCCESS) error_ = "cannot write " + m.path + ": " + cairo_status_to_string(status);
  return error_.empty();
}

}  // namespace vfleet::plot
