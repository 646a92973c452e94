# Paper Fig. 5 ("Path Circle Test"): a motorboat on a circle-following field is pushed off its
# circle by an encounter with another boat after about one lap, and returns to the circle.
# Run: build/bin/vfleet-launch deploy/scenarios/paper-circle.yaml --out out/paper-circle
name: paper-circle
origin: {lat_deg: 48.3817, lon_deg: -4.4944}
clock: {mode: lockstep, period_s: 0.1, duration_s: 450, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: 0, y: 50, heading_deg: 0}, mission: ../missions/paper-circle-m1.yaml}
  - {id: m2, kind: motorboat, start: {x: 170, y: 60, heading_deg: 180}, mission: ../missions/paper-circle-m2.yaml}
checks:
  - no_collision: {}
  - min_separation: {min_m: 5}
  - radial_error: {boat: m1, centre: [0, 0], radius_m: 50, max_m: 3, from_s: 20, to_s: 230, name: "m1 on the circle before the encounter (|r - 50| <= 3 m, 20-230 s)"}
  - radial_error: {boat: m1, centre: [0, 0], radius_m: 50, max_m: 3, from_s: 330, to_s: 450, name: "m1 back on the circle after the encounter (|r - 50| <= 3 m from 330 s)"}
plot: {extent: [-140, 190, -110, 130]}
