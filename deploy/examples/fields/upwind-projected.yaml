# A sailboat's goal dead upwind: a long-range attractive point at (0, 200) seen through the
# no-go projection, wind from the north (90 degrees), no-go half angle 45 degrees.
# plot: --extent -150,150,-50,250 --stream 0,-20
project:
  wind_from_deg: 90
  half_angle_deg: 45
  of:
    shift: {x: 0, y: 200, of: {scale: {k: 20, of: attract_point_long}}}
