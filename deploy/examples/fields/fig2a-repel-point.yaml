# Paper Fig. 2 (left), equation (7): repulsive point, magnitude 1/r.
# plot: --extent -5,5,-5,5
repel_point
