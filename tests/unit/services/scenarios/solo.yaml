# One motorboat and nothing else (no broadcaster): the service tests' smallest fleet.
name: service-solo
clock: {mode: lockstep, period_s: 0.1, duration_s: 60, step_timeout_s: 2}
boats:
  - id: m1
    kind: motorboat
    start: {x: 0, y: 0, heading_deg: 90}
    mission:
      name: east
      phases:
        - name: run
          field: go_x
          transitions:
            - when: {time_in_phase_s: 20}
              goto: stop
        - name: stop
          stop_motor: true
          field: go_x
