# Line following (section 2.1): attract_line + go_x turned and moved onto the line A -> B,
# A = (-100, -50), B = (100, 50): rotate by atan2(100, 200) = 26.565 degrees, shift onto A.
# plot: --extent -150,150,-150,150 --stream -140,60 --stream 0,-140
shift:
  x: -100
  y: -50
  of:
    rotate:
      deg: 26.56505117707799
      of:
        add: [attract_line, go_x]
