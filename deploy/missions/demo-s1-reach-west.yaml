# Sailboat s1: a beam reach west along y = 60 (wind from the north), then lie to at the mark.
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
    stop_motor: true
    field: go_x
