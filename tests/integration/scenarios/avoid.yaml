# Three boats (two motorboats, a sailboat) crossing among two moving obstacles.
name: avoid
wind: {from_deg: 90, speed_mps: 3}
clock: {mode: lockstep, period_s: 0.1, duration_s: 260, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: -120, y: 0, heading_deg: 0}, mission: ../../../deploy/missions/demo-m1-east.yaml}
  - {id: m2, kind: motorboat, start: {x: 0, y: -120, heading_deg: 90}, mission: ../../../deploy/missions/demo-m2-north.yaml}
  - {id: s1, kind: sailboat, start: {x: 150, y: 60, heading_deg: 180}, mission: ../../../deploy/missions/demo-s1-reach-west.yaml}
obstacles:
  - {id: zodiac, radius_m: 2.5, start: [-60, -60], velocity: {x_mps: 1.0, y_mps: 1.0}}
  - {id: tender, radius_m: 4, waypoints: [{t_s: 0, x: 80, y: 80}, {t_s: 260, x: -80, y: -20}]}
checks:
  - no_collision: {}
  - min_separation: {min_m: 4}
  - phase_reached: {boat: s1, phase: arrived}
