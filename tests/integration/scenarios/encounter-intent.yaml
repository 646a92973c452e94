# A fleet boat that turns across another's track: m2 runs parallel to m1, 40 m to the north and
# 40 m ahead, then its mission turns it south, at m1's line. m1 watches it with a cpa condition
# and stops when it will come within 15 m. With m2's intent (what its controller steers for,
# passed on by physics) m1 sees the turn the step after m2 decides it; the control
# (encounter-intent-hidden.yaml, m2 with share_intent: false) only once m2's velocity has swung
# round (tests/integration/encounter_test.py intent runs both and compares).
name: encounter-intent
clock: {mode: lockstep, period_s: 0.1, duration_s: 75, step_timeout_s: 3}
boats:
  - id: m1
    kind: motorboat
    start: {x: -100, y: 0, heading_deg: 0}
    mission:
      name: watch-m2
      phases:
        - name: transit
          field: {add: [attract_line, go_x]}
          transitions: [{when: {cpa: {contact: m2, within_m: 15, before_s: 45}}, goto: hold}]
        - {name: hold, field: go_x, stop_motor: true}
  - id: m2
    kind: motorboat
    start: {x: -60, y: 40, heading_deg: 0}
    mission:
      name: turn-south
      phases:
        - name: east
          field: go_x
          transitions: [{when: {time_in_phase_s: 30}, goto: south}]
        - {name: south, field: {rotate: {deg: -90, of: go_x}}}
checks:
  - no_collision: {}
plot: {extent: [-110, 30, -60, 50]}
