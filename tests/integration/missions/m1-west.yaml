# Pushed mid-run: turn m1 around, westward along y = -30.
name: m1-west
phases:
  - name: westward
    field:
      add:
        - shift: {y: -30, of: {rotate: {deg: 180, of: {add: [attract_line, go_x]}}}}
        - repel_contacts: {k: 50, range_m: 50}
