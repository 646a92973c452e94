#pragma once
// A closed-loop track drawn over the field that steered it: the field as light grey arrows in
// the background (direction only: the track is the subject, so the field must not compete
// with it), the track, a start dot, an end triangle along the final heading, and the wind.

#include <optional>
#include <string>
#include <vector>

#include "common/field/field.hpp"
#include "common/plot/canvas.hpp"
#include "common/vehicle/closed_loop.hpp"

namespace vfleet::field_cli {

struct TrackPlotOptions {
  std::string path;                   // .png or .svg
  std::string title;
  std::optional<plot::Extent> extent;  // default: TrackExtent(track)
  int grid = 25;                      // background arrows per side
  std::string track_label;            // legend text for the track
  std::optional<vehicle::Wind> wind;  // the mean wind, drawn as an arrow when given
  double gust_speed_std_mps = 0.0;    // named in the wind's legend entry when > 0
  field::EvalContext live;            // what live nodes see for the background arrows
};

// The track's bounding box with a 10% margin (at least 10 m), made square about its centre, so
// that the equal-aspect canvas uses its area and turns look like turns.
plot::Extent TrackExtent(const std::vector<vehicle::TrackSample>& track);

// Throws std::invalid_argument for a bad file type or extent (bad usage), and returns false with
// the message in `error` if the file could not be written.
bool PlotTrack(const field::Field& field, const std::vector<vehicle::TrackSample>& track,
               const TrackPlotOptions& options, std::string& error);

}  // namespace vfleet::field_cli
