# The control of encounter-intent.yaml: m2 keeps its intent to itself (share_intent: false), so
# m1 predicts it along its velocity and sees its turn only once the velocity has swung round.
name: encounter-intent-hidden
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
    share_intent: false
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
