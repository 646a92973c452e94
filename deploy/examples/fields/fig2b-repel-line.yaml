# Paper Fig. 2 (right), equation (8) read as its text: the x axis repels, magnitude 1/|y|.
# plot: --extent -5,5,-5,5
repel_line
