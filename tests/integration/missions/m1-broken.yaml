# Structurally a mission, but its transition aims at a phase that does not exist: the boat
# must refuse it and keep what it runs. (Pushed with vfleet-shore push --unchecked.)
name: m1-broken
phases:
  - name: astray
    field: go_x
    transitions:
      - when: {time_in_phase_s: 5}
        goto: nowhere
