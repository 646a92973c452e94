# Paper Fig. 1f, equation (6): short-range attractive point, magnitude 1/r.
# plot: --extent -5,5,-5,5
attract_point_short
