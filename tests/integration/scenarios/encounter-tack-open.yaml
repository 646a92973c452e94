# A sailboat beating into a north wind, its field 10 deg west of it, a moored vessel up its nearer
# (north-west) tack: chooses the other tack
# (tests/integration/encounter_test.py tack_choice runs both and compares their first legs).
name: encounter-tack-open
wind: {from_deg: 90, speed_mps: 5, gust_mps: 0.3, seed: 5}
clock: {mode: lockstep, period_s: 0.1, duration_s: 60, step_timeout_s: 3}
boats:
  - id: s1
    kind: sailboat
    start: {x: 0, y: 0, heading_deg: 270}
    mission:
      name: beat-north
      phases:
        - name: beat
          field: {project_wind: {half_angle_deg: 45, open_tack_s: 60, of: {add: [{rotate: {deg: 100, of: go_x}}, {repel_contacts: {k: 80, range_m: 60}}]}}}
obstacles:
  - {id: moored, radius_m: 6, start: [-60, 60], velocity: {x_mps: 0, y_mps: 0}}
checks:
  - no_collision: {}
plot: {extent: [-150, 150, -20, 220]}
