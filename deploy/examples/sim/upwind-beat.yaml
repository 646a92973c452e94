# An upwind leg: a long-range attractive point 1 km dead upwind of the start, wind from the
# north (90 degrees), seen through the no-go projection (half angle 45 degrees). Wherever the
# goal lies within 45 degrees of the wind the field points along the nearer close-hauled
# course, which crosses the wind axis, so the boat beats up in tacks; inside the laylines
# it points straight at the goal, which the boat then rounds.
# vfleet-field sim deploy/examples/sim/upwind-beat.yaml --boat sailboat --start -20,0,0 --wind 90,5 --duration 240 -o upwind.csv --plot upwind.png
project:
  wind_from_deg: 90
  half_angle_deg: 45
  of:
    shift: {x: 0, y: 1000, of: {scale: {k: 20, of: attract_point_long}}}
