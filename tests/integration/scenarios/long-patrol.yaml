# Two motorboats loitering for a long time: a fleet to push missions to while it runs.
name: long-patrol
clock: {mode: lockstep, period_s: 0.1, duration_s: 3000, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: 0, y: -40, heading_deg: 0}, mission: ../../../deploy/missions/demo-m1-east.yaml}
  - {id: m2, kind: motorboat, start: {x: 0, y: 160, heading_deg: 0}, mission: ../../../deploy/missions/demo-m2-north.yaml}
checks:
  - no_collision: {}
