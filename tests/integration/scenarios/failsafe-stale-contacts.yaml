# A motorboat among two moving obstacles whose mission halts it once its contacts are 1.5 s
# stale, and a second with the default (5 s): the broadcaster is killed for good
# (tests/integration/fault_test.py). At 10x real time, so that the run lasts long enough to be
# watched.
name: failsafe-stale-contacts
clock: {mode: scaled, speed: 10, period_s: 0.1, duration_s: 90, step_timeout_s: 2}
boats:
  - id: m1
    kind: motorboat
    start: {x: 0, y: 0, heading_deg: 0}
    mission:
      name: east-halting
      failsafes: {stale_contacts: {after_s: 1.5, action: halt}}
      phases:
        - {name: east, field: {add: [go_x, {repel_contacts: {k: 60, range_m: 50}}]}}
  - {id: m2, kind: motorboat, start: {x: 0, y: 80, heading_deg: 0}, mission: {name: east, phases: [{name: run, field: go_x}]}}
obstacles:
  - {id: drifter, radius_m: 1, start: [60, -60], velocity: {x_mps: 0.3, y_mps: 0.2}}
  - {id: ferry, radius_m: 5, start: [-100, 150], velocity: {x_mps: 1.0, y_mps: 0}}
