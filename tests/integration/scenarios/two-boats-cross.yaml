# Two motorboats on crossing lines (no broadcaster): they must pass each other.
name: two-boats-cross
clock: {mode: lockstep, period_s: 0.1, duration_s: 200, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: -100, y: 0, heading_deg: 0}, mission: ../../../deploy/missions/demo-m1-east.yaml}
  - {id: m2, kind: motorboat, start: {x: 0, y: -100, heading_deg: 90}, mission: ../../../deploy/missions/demo-m2-north.yaml}
checks:
  - no_collision: {}
  - min_separation: {min_m: 4}
