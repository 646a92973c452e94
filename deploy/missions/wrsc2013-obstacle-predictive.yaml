# The WRSC 2013 obstacle task with predictive avoidance: the `cpa` switch of
# wrsc2013-obstacle-cpa.yaml, 10 s earlier (within 80 m in 40 s; 30 s leaves one run of the
# grid at 20.8 m), and in both phases the zodiac's repulsion predictive
# (predict_contacts: it also pushes at its closest approach) and following the passing rules
# (colregs: a zodiac to give way to turns the push to starboard). The paper's mission as
# printed stays in paper-wrsc2013-obstacle.yaml. Grid figures: README, "Robustness of the
# obstacle task".
name: wrsc2013-obstacle-predictive
phases:
  # The paper's first field: the four borders as repulsive lines (magnitude 100/d; together
  # they push the boat to the middle of the square) and the zodiac as a repulsive point.
  - name: hold
    field:
      add:
        - shift: {y: 100, of: {scale: {k: 100, of: repel_line}}}
        - shift: {y: -100, of: {scale: {k: 100, of: repel_line}}}
        - shift: {x: 100, of: {rotate: {deg: 90, of: {scale: {k: 100, of: repel_line}}}}}
        - shift: {x: -100, of: {rotate: {deg: 90, of: {scale: {k: 100, of: repel_line}}}}}
        - colregs: {deg: 45, of: {predict_contacts: {horizon_s: 60, of: {repel_contacts: {k: 100, range_m: 100}}}}}
    transitions:
      - when: {contact_in_polygon: {contact: zodiac, polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]]}}
        goto: leave
      - when: {cpa: {contact: zodiac, within_m: 80, before_s: 40}}
        goto: leave
  # The paper's second field: line following with the zodiac as a repulsive point. The line is
  # fixed when the phase starts (bind): it runs through the zodiac and the boat, directed away
  # from the zodiac (bearing to the zodiac + 180 deg). That line meets the zodiac's straight
  # path only at the zodiac itself, so following it never crosses the path ahead of the zodiac.
  # It does run along the path when the zodiac comes straight at the boat; for that case the
  # zodiac's path at the switch (its position and course) is also a repulsive line, magnitude
  # 1000/d, which sends the boat off to whichever side of the path it is on.
  - name: leave
    bind:
      zx: {x_of: zodiac}
      zy: {y_of: zodiac}
      away: {bearing_to: zodiac, offset_deg: 180}
      zcourse: {course_of: zodiac}
    field:
      add:
        - shift: {x: $zx, y: $zy, of: {rotate: {deg: $away, of: {add: [attract_line, go_x]}}}}
        - shift: {x: $zx, y: $zy, of: {rotate: {deg: $zcourse, of: {scale: {k: 1000, of: repel_line}}}}}
        - colregs: {deg: 45, of: {predict_contacts: {horizon_s: 60, of: {repel_contacts: {k: 200, range_m: 200}}}}}
    transitions:
      - when: {outside_polygon_by: {polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]], distance_m: 100}}
        goto: stopped
  # 100 m beyond the borders: motor off, so that the boat is easy to pick up.
  - name: stopped
    stop_motor: true
    field: go_x
