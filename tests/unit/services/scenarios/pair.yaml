# Two motorboats on parallel courses, no broadcaster: physics' lock-step with more than one boat.
name: service-pair
clock: {mode: lockstep, period_s: 0.1, duration_s: 30, step_timeout_s: 2}
boats:
  - {id: m1, kind: motorboat, start: {x: 0, y: 0, heading_deg: 0}, mission: {name: east, phases: [{name: run, field: go_x}]}}
  - {id: m2, kind: motorboat, start: {x: 0, y: 20, heading_deg: 0}, mission: {name: east, phases: [{name: run, field: go_x}]}}
