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
  - min_separation: {min_m: 10}
  # Before the encounter (after the first 20 s of speeding up): on the circle.
  - radial_error: {boat: m1, centre: [0, 0], radius_m: 50, max_m: 2, from_s: 20, to_s: 240, name: "m1 within 2 m of the circle before the encounter (20-240 s)"}
  # The encounter: m2 closest to m1 at about 277 s. From 340 s (about 60 s later) m1 is back.
  - radial_error: {boat: m1, centre: [0, 0], radius_m: 50, max_m: 2, from_s: 340, to_s: 450, name: "m1 back within 2 m of the circle from 340 s (about 60 s after the encounter)"}
plot: {extent: [-140, 190, -110, 130]}
