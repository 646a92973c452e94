# Paper Fig. 1c, equation (3): attraction toward the x axis (magnitude 10 atan(|y|/50)).
# plot: --extent -150,150,-150,150
attract_line
