# A square of side 200 m (DEFG of the paper's obstacle task) held by four repulsive lines on its
# borders (x = +-100, y = +-100), each enlarged 100 times (magnitude 100/d).
# plot: --extent -150,150,-150,150 --stream -80,60 --stream 70,-90
add:
  - shift: {y: 100, of: {scale: {k: 100, of: repel_line}}}
  - shift: {y: -100, of: {scale: {k: 100, of: repel_line}}}
  - shift: {x: 100, of: {rotate: {deg: 90, of: {scale: {k: 100, of: repel_line}}}}}
  - shift: {x: -100, of: {rotate: {deg: 90, of: {scale: {k: 100, of: repel_line}}}}}
