# Line following along the x axis with a repulsive point (an obstacle) on the line at x = 0:
# the obstacle's influence is enlarged 150 times (magnitude 150/r: 10 at 15 m).
# plot: --extent -100,100,-100,100 --stream -95,2 --stream -95,-30 --stream -95,25
add:
  - attract_line
  - go_x
  - scale:
      k: 150
      of: repel_point
