# Simulated AIS traffic into the fleet over UDP on 127.0.0.1 (fleet_test.py ais_simulated starts
# `vfleet-ais simulate` once the broadcaster listens, and stops it before the run ends): what the
# feed reports reaches the boat, and what it stops reporting goes stale after 3 s.
name: ais-simulated
clock: {mode: realtime, period_s: 0.1, duration_s: 30}
boats:
  - {id: m1, kind: motorboat, start: {x: -100, y: 0, heading_deg: 0}, mission: ../../../deploy/missions/demo-m1-east.yaml}
ais: {udp_port: 29114, stale_after_s: 3}
