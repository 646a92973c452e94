# Paper Fig. 5, the circle test: motorboat m1 follows a 50 m circle about the origin, clockwise:
# equation (1) with r0 = 50 m plus the circular field (2), weighted down to magnitude 2 on the
# circle (the motorboat's speed follows the magnitude up to its 1.2 m/s cruise). The other
# boats are repulsive points (magnitude k/d within range_m): an encounter pushes m1 off the
# circle, and (1) brings it back.
name: paper-circle-m1
phases:
  - name: circle
    field:
      add:
        - gain: {g: 0.04, of: {add: [{attract_circle: {rho: 0.1, r0: 50}}, circular]}}
        - repel_contacts: {k: 60, range_m: 50}
