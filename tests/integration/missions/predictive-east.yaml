# Line following east along y = 0 with predictive avoidance under the passing rules: the
# encounter scenarios (encounter-*.yaml). Same line and gains as deploy/missions/demo-m1-east.yaml.
name: predictive-east
phases:
  - name: transit
    field:
      add:
        - add: [attract_line, go_x]
        - colregs: {deg: 45, of: {predict_contacts: {horizon_s: 60, of: {repel_contacts: {k: 80, range_m: 60}}}}}
