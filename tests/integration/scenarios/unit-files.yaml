# One motorboat and one scripted obstacle: what the systemd units' test (systemd_units_test.py)
# brings up from the installed programs, without physics.
name: unit-files
wind: {from_deg: 90, speed_mps: 3}
clock: {mode: lockstep, period_s: 0.1, duration_s: 60, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: -120, y: 0, heading_deg: 0}, mission: ../../../deploy/missions/demo-m1-east.yaml}
obstacles:
  - {id: zodiac, radius_m: 2.5, start: [-60, -60], velocity: {x_mps: 1.0, y_mps: 1.0}}
