# Rule 13: the motorboat comes up from astern on a slow barge holding the same line. It keeps
# clear and gets past (tests/integration/encounter_test.py checks that it ends ahead).
name: encounter-overtaking
clock: {mode: lockstep, period_s: 0.1, duration_s: 300, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: -150, y: 0, heading_deg: 0}, mission: ../missions/predictive-east.yaml}
obstacles:
  - {id: barge, radius_m: 5, start: [-90, 0], velocity: {x_mps: 0.4, y_mps: 0}}
checks:
  - no_collision: {}
  - min_separation: {boat: m1, other: barge, min_m: 10}
plot: {extent: [-160, 230, -80, 80]}
