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
    stop_motor: true
    field: go_x
