# Circle following (section 2.1): attract_circle + circular, enlarged to a 50 m circle.
# plot: --extent -100,100,-100,100 --stream 5,0 --stream -90,80
scale:
  k: 50
  of:
    add:
      - attract_circle: {rho: 0.5, r0: 1}
      - circular
