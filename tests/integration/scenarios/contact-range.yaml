# The avoid fleet with a contact range: each boat hears only the reports within 300 m of it
# (ais.range_m), from a list of its own. A ring of 24 anchored vessels 1.5 to 2 km out is never
# near a boat; a skiff coming in from 700 m east along m1's line enters m1's range and passes it.
# Lock-step: fleet_test.py contact_range compares its states.csv with the same fleet hearing all.
name: contact-range
wind: {from_deg: 90, speed_mps: 3}
clock: {mode: lockstep, period_s: 0.1, duration_s: 160, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: -120, y: 0, heading_deg: 0}, mission: ../../../deploy/missions/demo-m1-east.yaml}
  - {id: m2, kind: motorboat, start: {x: 0, y: -120, heading_deg: 90}, mission: ../../../deploy/missions/demo-m2-north.yaml}
  - {id: s1, kind: sailboat, start: {x: 150, y: 60, heading_deg: 180}, mission: ../../../deploy/missions/demo-s1-reach-west.yaml}
obstacles:
  - {id: zodiac, radius_m: 2.5, start: [-60, -60], velocity: {x_mps: 1.0, y_mps: 1.0}}
  - {id: tender, radius_m: 4, waypoints: [{t_s: 0, x: 80, y: 80}, {t_s: 260, x: -80, y: -20}]}
  - {id: skiff, radius_m: 3, start: [700, 4], velocity: {x_mps: -5, y_mps: 0}}
  - {id: far0, radius_m: 3, start: [1500, 0]}
  - {id: far1, radius_m: 3, start: [1468, 393]}
  - {id: far2, radius_m: 3, start: [1334, 770]}
  - {id: far3, radius_m: 3, start: [1103, 1103]}
  - {id: far4, radius_m: 3, start: [790, 1368]}
  - {id: far5, radius_m: 3, start: [414, 1545]}
  - {id: far6, radius_m: 3, start: [0, 1620]}
  - {id: far7, radius_m: 3, start: [-424, 1584]}
  - {id: far8, radius_m: 3, start: [-830, 1438]}
  - {id: far9, radius_m: 3, start: [-1188, 1188]}
  - {id: far10, radius_m: 3, start: [-1472, 850]}
  - {id: far11, radius_m: 3, start: [-1661, 445]}
  - {id: far12, radius_m: 3, start: [-1740, 0]}
  - {id: far13, radius_m: 3, start: [-1700, -456]}
  - {id: far14, radius_m: 3, start: [-1542, -890]}
  - {id: far15, radius_m: 3, start: [-1273, -1273]}
  - {id: far16, radius_m: 3, start: [-910, -1576]}
  - {id: far17, radius_m: 3, start: [-476, -1777]}
  - {id: far18, radius_m: 3, start: [-0, -1860]}
  - {id: far19, radius_m: 3, start: [487, -1816]}
  - {id: far20, radius_m: 3, start: [950, -1645]}
  - {id: far21, radius_m: 3, start: [1358, -1358]}
  - {id: far22, radius_m: 3, start: [1680, -970]}
  - {id: far23, radius_m: 3, start: [1893, -507]}
ais: {range_m: 300}
checks:
  - no_collision: {}
