# Sailboat s1: a beam reach west along y = 60 (wind from the north), then circle the mark.
name: s1-reach-west
phases:
  - name: reach
    field:
      project_wind:
        half_angle_deg: 45
        of:
          add:
            - shift: {y: 60, of: {rotate: {deg: 180, of: {add: [attract_line, go_x]}}}}
            - repel_contacts: {k: 80, range_m: 60}
    transitions:
      - when: {within: {x: -200, y: 60, radius_m: 25}}
        goto: arrived
  - name: arrived
    # A sailboat cannot stop on the spot: it rounds up and circles the mark (30 m) instead.
    field:
      project_wind:
        half_angle_deg: 45
        of:
          add:
            - shift: {x: -200, y: 60, of: {scale: {k: 30, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}}
            - repel_contacts: {k: 80, range_m: 60}
