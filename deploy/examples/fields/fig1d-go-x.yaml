# Paper Fig. 1d, equation (4): a constant field toward +x (east).
# plot: --extent -10,10,-10,10
go_x
