# Paper Fig. 5, the other boat: motorboat m2 waits with its motor stopped, then runs west along
# y = 60, just outside m1's circle, and meets m1 nearly head on at the top of the circle after
# m1's first lap. m2 is the stand-on boat: it does not give way (no repulsive contacts), so
# the whole avoidance is m1's. Once well past the circle it stops its motor.
name: paper-circle-m2
phases:
  - name: wait
    stop_motor: true
    field: go_x
    transitions:
      - when: {time_in_phase_s: 140}
        goto: westward
  - name: westward
    field: {shift: {y: 60, of: {rotate: {deg: 180, of: {add: [attract_line, go_x]}}}}}
    transitions:
      - when: {within: {x: -110, y: 60, radius_m: 10}}
        goto: stopped
  - name: stopped
    stop_motor: true
    field: go_x
