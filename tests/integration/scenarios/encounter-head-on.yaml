# Rule 14: two motorboats on reciprocal courses along one line, dead on. Both must turn to
# starboard and pass port to port (tests/integration/encounter_test.py checks the side).
name: encounter-head-on
clock: {mode: lockstep, period_s: 0.1, duration_s: 220, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: -130, y: 0, heading_deg: 0}, mission: ../missions/predictive-east.yaml}
  - {id: m2, kind: motorboat, start: {x: 130, y: 0, heading_deg: 180}, mission: ../missions/predictive-west.yaml}
checks:
  - no_collision: {}
  - min_separation: {min_m: 10}
plot: {extent: [-140, 140, -70, 70]}
