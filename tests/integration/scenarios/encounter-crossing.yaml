# Rule 15: a vessel crossing from the motorboat's starboard side, holding course and speed
# (the stand-on vessel). The motorboat gives way and passes astern of it
# (tests/integration/encounter_test.py checks that it crosses the ferry's track behind it).
name: encounter-crossing
clock: {mode: lockstep, period_s: 0.1, duration_s: 240, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: -150, y: 0, heading_deg: 0}, mission: ../missions/predictive-east.yaml}
obstacles:
  # Aimed at where m1 would be 125 s in, at 1 m/s from the south.
  - {id: ferry, radius_m: 4, start: [0, -125], velocity: {x_mps: 0, y_mps: 1.0}}
checks:
  - no_collision: {}
  - min_separation: {boat: m1, other: ferry, min_m: 10}
plot: {extent: [-160, 140, -130, 130]}
