# Paper Fig. 1a, equation (1): attraction to a circle of radius r0; rho sets how fast.
# plot: --extent -10,10,-10,10
attract_circle: {rho: 0.5, r0: 5}
