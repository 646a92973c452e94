# A sailboat steered dead upwind by its mission (missions/sail-upwind-then-tack-away.yaml): it
# pirouettes (reported: circling), then stops head to wind; the boat detects that it is in
# irons, reports it, and its mission tacks it away
# (tests/integration/encounter_test.py checks the event, the status and the escape).
name: encounter-in-irons
wind: {from_deg: 0, speed_mps: 5, gust_mps: 0.5, seed: 3}
clock: {mode: lockstep, period_s: 0.1, duration_s: 160, step_timeout_s: 3}
boats:
  - {id: s1, kind: sailboat, start: {x: 0, y: 0, heading_deg: 90}, mission: ../missions/sail-upwind-then-tack-away.yaml}
checks:
  - phase_reached: {boat: s1, phase: tack-away, before_s: 120}
plot: {extent: [-200, 40, -20, 220]}
