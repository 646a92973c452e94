# Two motorboats whose missions declare what to do when the shore station is lost: m1 circles a
# point after 2 s without a heartbeat, m2 goes to a safe point after 4 s. At 10x real time, so
# that the failsafes' wall-clock timeouts fall inside the run (tests/integration/fault_test.py).
name: failsafe-lost-shore
clock: {mode: scaled, speed: 10, period_s: 0.1, duration_s: 120, step_timeout_s: 2}
boats:
  - id: m1
    kind: motorboat
    start: {x: 0, y: 0, heading_deg: 0}
    mission:
      name: east-or-hold
      failsafes: {lost_shore: {after_s: 2, phase: hold}}
      phases:
        - {name: east, field: go_x}
        - name: hold
          field: {shift: {x: 40, y: 0, of: {scale: {k: 20, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}}}
  - id: m2
    kind: motorboat
    start: {x: 0, y: 60, heading_deg: 0}
    mission:
      name: east-or-home
      failsafes: {lost_shore: {after_s: 4, phase: home-point, resume: false}}
      phases:
        - {name: east, field: go_x}
        - name: home-point
          field: {shift: {x: -20, y: 60, of: {scale: {k: 30, of: attract_point_long}}}}
