# Paper Fig. 7, sailboat s1: a goal upwind, (90, 150), as a long-range attractive point
# seen through the measured wind's no-go zone (project_wind, 45 deg each side), so the boat
# tacks; every other boat of the fleet (their positions reach each boat as contacts) is a
# repulsive point, magnitude k/d within range_m.
name: paper-sailboats-s1
phases:
  - name: beat
    field:
      project_wind:
        half_angle_deg: 45
        of:
          add:
            - gain: {g: 10, of: {shift: {x: 90, y: 150, of: {scale: {k: 20, of: attract_point_long}}}}}
            - repel_contacts: {k: 200, range_m: 70}
    transitions:
      - when: {within: {x: 90, y: 150, radius_m: 25}}
        goto: arrived
  - name: arrived
    # A sailboat cannot stop on the spot: it rounds up and circles the mark (30 m) instead.
    field:
      project_wind:
        half_angle_deg: 45
        of:
          add:
            - gain: {g: 8, of: {shift: {x: 90, y: 150, of: {scale: {k: 30, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}}}}
            - repel_contacts: {k: 100, range_m: 40}
