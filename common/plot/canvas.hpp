#pragma once
// A metric plot on a PNG or SVG file (cairo): equal-aspect axes in metres with ticks and a title,
// a quiver layer for fields (arrows normalised, magnitude by colour with a colour bar), and
// polylines, markers and labels for tracks, obstacles and areas.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/plot/colormap.hpp"

namespace vfleet::plot {

struct Extent {
  double xmin = -10, xmax = 10, ymin = -10, ymax = 10;
  bool Valid() const noexcept { return xmax > xmin && ymax > ymin; }
  bool Contains(const Eigen::Vector2d& p) const noexcept {
    return p.x() >= xmin && p.x() <= xmax && p.y() >= ymin && p.y() <= ymax;
  }
};

using VectorFn = std::function<Eigen::Vector2d(const Eigen::Vector2d&)>;

class Canvas {
 public:
  // The file type follows the extension (.png or .svg); throws std::invalid_argument otherwise.
  Canvas(const std::string& path, const Extent& extent, const std::string& title,
         int width_px = 1000, int height_px = 900);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  // An n x n grid of arrows at cell centres, with a colour bar of the magnitudes.
  void Quiver(const VectorFn& field, int n);
  // A streamline from start, following the field's direction both ways until it leaves the
  // extent, stalls, or reaches max_length_m.
  void Streamline(const VectorFn& field, const Eigen::Vector2d& start, double max_length_m);

  void Polyline(const std::vector<Eigen::Vector2d>& points, Rgb colour, double width_px,
                bool closed = false, bool dashed = false);
  void Circle(const Eigen::Vector2d& centre, double radius_m, Rgb colour, double width_px,
              bool filled = false);
  void Dot(const Eigen::Vector2d& p, Rgb colour, double radius_px);
  // A triangle pointing along heading_rad (math frame), e.g. a boat's end position.
  void Triangle(const Eigen::Vector2d& p, double heading_rad, Rgb colour, double size_px);
  void Label(const Eigen::Vector2d& p, const std::string& text, Rgb colour);
  // A legend entry in the top-left corner of the plot area, one per call, in order.
  void LegendEntry(const std::string& text, Rgb colour);

  // Draws axes and frame and writes the file; called by the destructor if not called before.
  // Returns false (and leaves the message in error()) if the file could not be written.
  bool Finish();
  const std::string& error() const noexcept { return error_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string error_;
};

}  // namespace vfleet::plot
