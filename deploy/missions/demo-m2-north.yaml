# Motorboat m2: north along x = 0, across m1's line at the origin, then loiter around (0, 200).
name: m2-north-then-loiter
phases:
  - name: transit
    field:
      add:
        - rotate: {deg: 90, of: {add: [attract_line, go_x]}}
        - repel_contacts: {k: 80, range_m: 60}
    transitions:
      - when: {within: {x: 0, y: 200, radius_m: 45}}
        goto: loiter
  - name: loiter
    field:
      add:
        - shift: {x: 0, y: 200, of: {scale: {k: 40, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}}
        - repel_contacts: {k: 80, range_m: 60}
