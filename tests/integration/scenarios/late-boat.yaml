# m2's process starts 4 s (wall) after the others: it must still get its mission (transient
# local) and carry it out.
name: late-boat
# Scaled time (20x), so that the run is still going when the late process comes up.
clock: {mode: scaled, speed: 20, period_s: 0.1, duration_s: 300}
boats:
  - {id: m1, kind: motorboat, start: {x: -100, y: 0, heading_deg: 0}, mission: ../../../deploy/missions/demo-m1-east.yaml}
  - {id: m2, kind: motorboat, start: {x: 0, y: 120, heading_deg: 90}, start_delay_s: 4, mission: ../../../deploy/missions/demo-m2-north.yaml}
checks:
  - phase_reached: {boat: m2, phase: loiter}
  - no_collision: {}
