# Real AIS traffic into the fleet: a logged NMEA file and a UDP feed on 127.0.0.1, decoded by
# vfleet-ais broadcast into contacts in the local frame (origin off Victoria BC).
name: ais-feeds
origin: {lat_deg: 48.3816, lon_deg: -123.3953}
clock: {mode: scaled, speed: 10, period_s: 0.1, duration_s: 120}
boats:
  - {id: m1, kind: motorboat, start: {x: -100, y: 0, heading_deg: 0}, mission: ../../../deploy/missions/demo-m1-east.yaml}
ais: {files: [../data/ais-one.nmea], udp_port: 29110, stale_after_s: 600}
checks:
  - no_collision: {}
