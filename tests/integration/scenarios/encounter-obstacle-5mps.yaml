# The robustness grid's hardest case for the paper's mission (README, "Robustness of the
# obstacle task", FE+0_h+0_v5_t100): the zodiac enters the square DEFG at the middle of its east
# side at t = 100 s, at 5 m/s, straight at the boat holding the middle. With the paper's mission
# the boat passes it at 19.3 m; with deploy/missions/wrsc2013-obstacle-predictive.yaml (the cpa
# switch, predictive repulsion under the passing rules) every check of the paper scenario holds.
name: encounter-obstacle-5mps
clock: {mode: lockstep, period_s: 0.1, duration_s: 400, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: -55, y: -70, heading_deg: 45}, mission: ../../../deploy/missions/wrsc2013-obstacle-predictive.yaml}
obstacles:
  - {id: zodiac, radius_m: 2.5, start: [600, 0], velocity: {x_mps: -5, y_mps: 0}}
checks:
  - no_collision: {}
  - inside_area: {boat: m1, polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]], until_phase: leave, name: "m1 inside DEFG until it leaves"}
  - min_separation: {boat: m1, other: zodiac, min_m: 25, name: "m1 never closer than 25 m to the zodiac"}
  - outside_area: {boat: m1, polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]], by_m: 0, name: "m1 leaves DEFG"}
  - phase_reached: {boat: m1, phase: stopped, name: "m1 stops its motor"}
  - outside_area: {boat: m1, polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]], by_m: 100, at_end: true, name: "m1 ends >= 100 m beyond the borders"}
plot: {extent: [-300, 300, -260, 260]}
