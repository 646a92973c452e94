# The main job: four boats (two motorboats, two sailboats) on crossing missions among two moving
# obstacles, wind from the north. Run with: build/bin/vfleet-launch deploy/scenarios/fleet-demo.yaml
name: fleet-demo
origin: {lat_deg: 48.3817, lon_deg: -4.4944}   # off Brest, where WRSC 2013 was sailed
wind: {from_deg: 90, speed_mps: 3, gust_mps: 0.3, seed: 2013}
current: {x_mps: 0.05, y_mps: 0}
clock: {mode: lockstep, period_s: 0.1, duration_s: 420, step_timeout_s: 3}
boats:
  - {id: m1, kind: motorboat, start: {x: -220, y: 0, heading_deg: 0}, mission: ../missions/demo-m1-east.yaml}
  - {id: m2, kind: motorboat, start: {x: 0, y: -220, heading_deg: 90}, mission: ../missions/demo-m2-north.yaml}
  - {id: s1, kind: sailboat, start: {x: 220, y: 60, heading_deg: 180}, mission: ../missions/demo-s1-reach-west.yaml}
  - {id: s2, kind: sailboat, start: {x: 60, y: -200, heading_deg: 45}, mission: ../missions/demo-s2-beat-north.yaml}
obstacles:
  - {id: zodiac, name: zodiac, radius_m: 2.5, start: [-200, -150], velocity: {x_mps: 1.2, y_mps: 0.9}}
  - id: tender
    name: buoy tender
    radius_m: 4
    waypoints:
      - {t_s: 0, x: 150, y: 150}
      - {t_s: 200, x: -50, y: 100}
      - {t_s: 420, x: -150, y: -100}
checks:
  - no_collision: {}
  - min_separation: {min_m: 4}
  - phase_reached: {boat: m1, phase: loiter, before_s: 400}
  - phase_reached: {boat: m2, phase: loiter, before_s: 400}
  - phase_reached: {boat: s1, phase: arrived, before_s: 400}
  - phase_reached: {boat: s2, phase: arrived, before_s: 420}
plot: {extent: [-280, 280, -260, 300]}
