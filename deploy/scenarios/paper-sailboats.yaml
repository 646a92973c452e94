# Paper Fig. 7 (sailboat simulation): three sailboats beat to marks upwind (wind from the north,
# 2.5 m/s), tacking through the no-go projection of the measured wind, and cross each other's
# paths; each keeps clear of the others, whose positions reach it as contacts. s1 and s2 start
# on opposite sides and sail to the marks on the other side; s3 beats dead upwind between them.
# Run: build/bin/vfleet-launch deploy/scenarios/paper-sailboats.yaml --out out/paper-sailboats
name: paper-sailboats
origin: {lat_deg: 48.3817, lon_deg: -4.4944}
wind: {from_deg: 90, speed_mps: 2.5, gust_mps: 0.2, seed: 2013}
clock: {mode: lockstep, period_s: 0.1, duration_s: 240, step_timeout_s: 3}
boats:
  - {id: s1, kind: sailboat, start: {x: -90, y: -150, heading_deg: 45}, mission: ../missions/paper-sailboats-s1.yaml}
  - {id: s2, kind: sailboat, start: {x: 90, y: -150, heading_deg: 135}, mission: ../missions/paper-sailboats-s2.yaml}
  - {id: s3, kind: sailboat, start: {x: 0, y: -170, heading_deg: 45}, mission: ../missions/paper-sailboats-s3.yaml}
checks:
  - no_collision: {}
  - min_separation: {min_m: 10}
  - phase_reached: {boat: s1, phase: arrived, before_s: 220}
  - phase_reached: {boat: s2, phase: arrived, before_s: 220}
  - phase_reached: {boat: s3, phase: arrived, before_s: 220}
plot: {extent: [-200, 200, -200, 230]}
