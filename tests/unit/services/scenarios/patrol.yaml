# The service tests' fleet (tests/unit/services/): a motorboat that runs east and loiters, a
# sailboat on a reach that then circles, and one scripted obstacle, in lock-step.
name: service-patrol
wind: {from_deg: 90, speed_mps: 4}
clock: {mode: lockstep, period_s: 0.1, duration_s: 120, step_timeout_s: 2}
boats:
  - id: m1
    kind: motorboat
    start: {x: -40, y: 0, heading_deg: 0}
    mission:
      name: east-then-loiter
      phases:
        - name: transit
          field: {add: [{add: [attract_line, go_x]}, {repel_contacts: {k: 80, range_m: 60}}]}
          transitions:
            - when: {within: {x: 40, y: 0, radius_m: 10}}
              goto: loiter
        - name: loiter
          field: {shift: {x: 60, y: 0, of: {scale: {k: 20, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}}}
  - id: s1
    kind: sailboat
    start: {x: 0, y: -60, heading_deg: 180}
    mission:
      name: reach-then-circle
      phases:
        - name: reach
          field: {project_wind: {of: {rotate: {deg: 180, of: go_x}}}}
          transitions:
            - when: {time_in_phase_s: 30}
              goto: circle
        - name: circle
          field: {shift: {x: -40, y: -60, of: {scale: {k: 30, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}}}
obstacles:
  - {id: buoy, radius_m: 1, start: [0, 40]}
