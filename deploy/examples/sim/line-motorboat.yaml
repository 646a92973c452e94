# Line following (section 2.1): attract_line + go_x turned and moved onto the line A -> B,
# A = (-100, -50), B = (100, 50), a motorboat starting 89 m north-west of the line, heading east.
# vfleet-field sim deploy/examples/sim/line-motorboat.yaml --boat motorboat --start -120,40,0 --duration 300 -o line-motorboat.csv --plot line-motorboat.png
shift:
  x: -100
  y: -50
  of:
    rotate:
      deg: 26.56505117707799
      of:
        add: [attract_line, go_x]
