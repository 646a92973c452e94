# The failsafe tests' fleet: a motorboat whose mission declares its failsafes (hold on a circle
# when the shore is lost, halt when the contacts go stale), one moving obstacle, and a second
# boat with the default failsafes. In real time, as a boat at sea: the failsafes count wall time.
name: service-failsafe
clock: {mode: realtime, period_s: 0.1, duration_s: 600, step_timeout_s: 2, watchdog_s: 3}
boats:
  - id: m1
    kind: motorboat
    start: {x: 0, y: 0, heading_deg: 0}
    mission:
      name: patrol-with-failsafes
      failsafes:
        lost_shore: {after_s: 5, phase: hold}
        stale_contacts: {after_s: 1, action: halt}
        stale_state: {after_s: 2}
      phases:
        - name: out
          field: go_x
          transitions:
            - when: {time_in_phase_s: 500}
              goto: hold
        - name: hold
          field: {shift: {x: 30, y: 0, of: {scale: {k: 20, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}}}
  - id: m2
    kind: motorboat
    start: {x: 0, y: 150, heading_deg: 0}
    mission: {name: east, phases: [{name: run, field: go_x}]}
obstacles:
  - {id: drifter, radius_m: 1, start: [0, -60], velocity: {x_mps: 1.0, y_mps: 0.5}}
