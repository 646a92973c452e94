# Two motorboats among more obstacles than one contact list carries (300: tests/integration/
# fault_test.py writes them in place of the empty list).
name: many-contacts
clock: {mode: lockstep, period_s: 0.1, duration_s: 20, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: 0, y: 0, heading_deg: 0}, mission: {name: east, phases: [{name: run, field: {add: [go_x, {repel_contacts: {k: 30, range_m: 30}}]}}]}}
  - {id: m2, kind: motorboat, start: {x: 0, y: 20, heading_deg: 0}, mission: {name: east, phases: [{name: run, field: {add: [go_x, {repel_contacts: {k: 30, range_m: 30}}]}}]}}
obstacles: []
