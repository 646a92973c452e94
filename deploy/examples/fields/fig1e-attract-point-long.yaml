# Paper Fig. 1e, equation (5): long-range attractive point, magnitude exp(-1/r).
# plot: --extent -5,5,-5,5
attract_point_long
