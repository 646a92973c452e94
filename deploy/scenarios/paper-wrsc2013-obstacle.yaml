# Paper Fig. 6 ("Path Obstacle Avoidance Task", WRSC 2013): the motorboat holds the 200 m square
# DEFG, D (-100, 100), E (100, 100), F (100, -100), G (-100, -100); the zodiac enters it between
# D and G; the boat leaves the square without crossing the zodiac's path and stops its motor
# 100 m beyond the borders. Everything the boat does is in its mission file.
# Run: build/bin/vfleet-launch deploy/scenarios/paper-wrsc2013-obstacle.yaml --out out/paper-wrsc2013-obstacle
name: paper-wrsc2013-obstacle
origin: {lat_deg: 48.3817, lon_deg: -4.4944}
clock: {mode: lockstep, period_s: 0.1, duration_s: 360, step_timeout_s: 3}
boats:
  # Point 1 of the figure: where the boat is put in the water, inside the square.
  - {id: m1, kind: motorboat, start: {x: -55, y: -70, heading_deg: 45}, mission: ../missions/paper-wrsc2013-obstacle.yaml}
obstacles:
  # The zodiac: from the west, across the side DG into the square, at 1.5 m/s.
  - {id: zodiac, name: zodiac, radius_m: 2.5, start: [-280, 40], velocity: {x_mps: 1.5, y_mps: -0.25}}
checks:
  - no_collision: {}
  - inside_area: {boat: m1, polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]], until_phase: leave, name: "m1 inside DEFG until the zodiac enters"}
  - min_separation: {boat: m1, other: zodiac, min_m: 25, name: "m1 never closer than 25 m to the zodiac"}
  - outside_area: {boat: m1, polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]], by_m: 0, name: "m1 leaves DEFG"}
  - phase_reached: {boat: m1, phase: stopped, name: "m1 stops its motor (phase 'stopped')"}
  - outside_area: {boat: m1, polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]], by_m: 100, at_end: true, name: "m1 ends >= 100 m beyond the borders"}
plot: {extent: [-300, 260, -260, 260]}
