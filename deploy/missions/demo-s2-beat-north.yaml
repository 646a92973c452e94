# Sailboat s2: a beat to a mark dead upwind at (60, 220): the goal seen through the measured
# wind's no-go zone, so it tacks; every contact is kept clear.
name: s2-beat-north
phases:
  - name: beat
    field:
      project_wind:
        half_angle_deg: 45
        of:
          add:
            - gain: {g: 10, of: {shift: {x: 60, y: 220, of: {scale: {k: 20, of: attract_point_long}}}}}
            - repel_contacts: {k: 80, range_m: 60}
    transitions:
      - when: {within: {x: 60, y: 220, radius_m: 25}}
        goto: arrived
  - name: arrived
    # A sailboat cannot stop on the spot: it rounds up and circles the mark (30 m) instead.
    field:
      project_wind:
        half_angle_deg: 45
        of:
          add:
            - shift: {x: 60, y: 220, of: {scale: {k: 30, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}}
            - repel_contacts: {k: 80, range_m: 60}
