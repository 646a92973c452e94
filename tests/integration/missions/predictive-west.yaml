# Line following west along y = 0 with predictive avoidance under the passing rules: the
# head-on encounter (encounter-head-on.yaml) meets predictive-east.yaml on the same line.
name: predictive-west
phases:
  - name: transit
    field:
      add:
        - rotate: {deg: 180, of: {add: [attract_line, go_x]}}
        - colregs: {deg: 45, of: {predict_contacts: {horizon_s: 60, of: {repel_contacts: {k: 80, range_m: 60}}}}}
