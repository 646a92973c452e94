# Circle following from far off: the 50 m circle of section 2.1 (attract_circle + circular,
# enlarged 50 times), a motorboat starting 150 m outside it, heading east.
# vfleet-field sim deploy/examples/sim/circle-from-far.yaml --boat motorboat --start 0,-200,0 --duration 900 -o circle.csv --plot circle.png
scale:
  k: 50
  of:
    add:
      - attract_circle: {rho: 0.5, r0: 1}
      - circular
