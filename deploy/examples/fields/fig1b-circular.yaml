# Paper Fig. 1b, equation (2): a circular field, turning clockwise about the origin.
# plot: --extent -10,10,-10,10
circular
