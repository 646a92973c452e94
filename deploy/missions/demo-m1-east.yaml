# Motorboat m1: east along y = 0 (line following), keeping clear of every contact, then loiter
# on a 40 m circle around (200, 0).
name: m1-east-then-loiter
phases:
  - name: transit
    field:
      add:
        - add: [attract_line, go_x]
        - repel_contacts: {k: 80, range_m: 60}
    transitions:
      - when: {within: {x: 200, y: 0, radius_m: 45}}
        goto: loiter
  - name: loiter
    field:
      add:
        - shift: {x: 200, y: 0, of: {scale: {k: 40, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}}
        - repel_contacts: {k: 80, range_m: 60}
