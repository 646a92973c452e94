# A sailboat that runs west before an east wind, to be sent home: its home (the start) lies dead
# upwind of it, so it must beat back.
name: service-upwind-home
wind: {from_deg: 0, speed_mps: 4}
clock: {mode: lockstep, period_s: 0.1, duration_s: 400, step_timeout_s: 2}
boats:
  - id: s1
    kind: sailboat
    start: {x: 0, y: 0, heading_deg: 180}
    mission:
      name: run-west
      phases:
        - name: run
          field: {project_wind: {of: {rotate: {deg: 180, of: go_x}}}}
