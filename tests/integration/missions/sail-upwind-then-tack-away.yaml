# A sailboat's mission that steers it dead upwind (go_x with the wind from the east, and no
# no-go projection): the boat is held in irons. Its status and events say so (dead end
# 'in_irons', once it has been so for 10 s), and the mission names the escape: it then tacks
# away onto a reach.
name: sail-upwind-then-tack-away
phases:
  - name: upwind
    field: go_x
    transitions:
      - when: {dead_end: {kind: in_irons}}
        goto: tack-away
  - name: tack-away
    field: {project_wind: {half_angle_deg: 45, of: {rotate: {deg: 120, of: go_x}}}}
