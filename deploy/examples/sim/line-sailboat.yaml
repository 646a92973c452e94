# Line following for a sailboat: the line A -> B of line-motorboat.yaml (A = (-100, -50),
# B = (100, 50), 63 degrees off a north wind: a close reach) seen through the no-go projection.
# From the south-east side the plain line field asks for 84 degrees, 6 degrees off the wind;
# `project` turns that into close-hauled (45 degrees) until the boat is on the line.
# vfleet-field sim deploy/examples/sim/line-sailboat.yaml --boat sailboat --start 0,-150,0 --wind 90,5 --duration 120 -o line-sailboat.csv --plot line-sailboat.png
project:
  wind_from_deg: 90
  half_angle_deg: 45
  of:
    shift:
      x: -100
      y: -50
      of:
        rotate:
          deg: 26.56505117707799
          of:
            add: [attract_line, go_x]
