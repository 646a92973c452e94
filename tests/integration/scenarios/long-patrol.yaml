# Two motorboats loitering for a long time: a fleet to push missions to while it runs.
name: long-patrol
# Scaled time (20x, up to 150 s wall): the test pushes missions and commands while it runs, and
# stops it with Ctrl-C when done.
clock: {mode: scaled, speed: 20, period_s: 0.1, duration_s: 3000}
boats:
  - {id: m1, kind: motorboat, start: {x: 0, y: -40, heading_deg: 0}, mission: ../../../deploy/missions/demo-m1-east.yaml}
  - {id: m2, kind: motorboat, start: {x: 0, y: 160, heading_deg: 0}, mission: ../../../deploy/missions/demo-m2-north.yaml}
checks:
  - no_collision: {}
