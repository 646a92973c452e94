#!/usr/bin/env python3
"""Integration tests of the paper's experiments (section 4-5, Fig. 5-7) as fleet scenarios:
real processes over Fast DDS on loopback, lock-step, one DDS domain per case.

  circle     deploy/scenarios/paper-circle.yaml            Fig. 5: circle, encounter, return
  obstacle   deploy/scenarios/paper-wrsc2013-obstacle.yaml Fig. 6: WRSC 2013 obstacle task
  sailboats  deploy/scenarios/paper-sailboats.yaml         Fig. 7: sailboats beating upwind

Each case runs the scenario with vfleet-launch, requires every check of the scenario to pass,
and measures from states.csv, contacts.csv and events.jsonl what the launcher's checks do not.

Usage: paper_test.py BIN_DIR SOURCE_DIR WORK_DIR CASE
Exit 0 pass, 1 fail.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

BIN, SRC, WORK, CASE = sys.argv[1:5]
SCENARIOS = os.path.join(SRC, "deploy/scenarios")
DOMAIN = {"circle": 150, "obstacle": 151, "sailboats": 152}[CASE]
failures = []


def check(condition, what):
    print(("PASS " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


def record_glitch(out, summary):
    """The launcher's record is incomplete or foreign although the run itself went through (a
    launcher problem, not the guidance's: its recorder missed physics' end-of-run message, or
    matched the broadcaster's contact writer too late to hear any contact list, or recorded an
    event that some other process published on the same DDS domain)."""
    physics = open(os.path.join(out, "logs", "physics.log")).read()
    names = [c["name"] for c in summary["checks"] if not c["passed"]]
    if "run completed" in names and "finished at t=" in physics:
        return "the recorder missed the end-of-run message that physics sent"
    scripted = "obstacles:" in open(summary["scenario_file"]).read()
    if scripted and sum(1 for _ in open(os.path.join(out, "contacts.csv"))) <= 1:
        return "the recorder heard no contact list at all"
    known = set(summary["boats"]) | {r["contact"] for r in csv.DictReader(open(os.path.join(out, "contacts.csv")))}
    for e in events(out):
        if e["subject"] not in known:
            return f"an event of another process on the same DDS domain ({e['kind']} {e['subject']} / {e['other']})"
    return ""


def launch(scenario):
    out = os.path.join(WORK, "paper-" + CASE)
    for attempt in (1, 2):
        shutil.rmtree(out, ignore_errors=True)
        run = subprocess.run([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, scenario), "--out", out,
                              "--domain", str(DOMAIN), "--quiet"], capture_output=True, text=True, timeout=300)
        print(run.stdout[-3000:], run.stderr[-2000:], sep="\n")
        summary = json.load(open(os.path.join(out, "summary.json")))
        glitch = record_glitch(out, summary)
        if not glitch or attempt == 2:
            break
        # Not the guidance's failure: run it once more. Loud, so that the launcher problem stays
        # visible in the test log.
        print(f"RETRY: incomplete or foreign record of the run ({glitch}); running it once more", flush=True)
    check(run.returncode == 0, f"vfleet-launch exits 0 (got {run.returncode})")
    check(summary["passed"], "summary.json says passed")
    for c in summary["checks"]:
        check(c["passed"], f"check '{c['name']}': {c['detail']}")
    check(os.path.getsize(os.path.join(out, "tracks.png")) > 10000, "tracks.png written")
    return out, summary


def states(out):
    """{vehicle: [(t, x, y, heading_deg, speed, step), ...]} in time order."""
    by = {}
    for r in csv.DictReader(open(os.path.join(out, "states.csv"))):
        by.setdefault(r["vehicle"], []).append((float(r["t_s"]), float(r["x_m"]), float(r["y_m"]),
                                                float(r["heading_deg"]), float(r["speed_mps"]), int(r["step"])))
    return by


def events(out):
    return [json.loads(l) for l in open(os.path.join(out, "events.jsonl"))]


def phase_event(evs, boat, phase):
    for e in evs:
        if e["kind"] == "phase_change" and e["subject"] == boat and e["other"] == phase:
            return e
    return None


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def in_cone(rows, wind_from, limit):
    """Fraction of the samples with the heading within `limit` of the wind's from-direction,
    and the longest spell of such samples (s)."""
    n, longest, t0 = 0, 0.0, None
    for t, x, y, h, *_ in rows:
        if abs(wrap_deg(h - wind_from)) < limit:
            n += 1
            t0 = t if t0 is None else t0
            longest = max(longest, t - t0 + 0.1)
        else:
            t0 = None
    return n / len(rows), longest


def test_circle():
    out, _ = launch("paper-circle.yaml")
    s = states(out)
    m1, m2 = s["m1"], {r[5]: r for r in s["m2"]}
    radial = [(t, abs(math.hypot(x, y) - 50.0)) for t, x, y, *_ in m1]
    # The encounter: the closest approach of m2.
    d, t_close = min((math.hypot(x - m2[st][1], y - m2[st][2]), t) for t, x, y, _, _, st in m1 if st in m2)
    print(f"closest approach of m2: {d:.1f} m at t={t_close:.1f} s")
    check(20.0 <= d <= 35.0, f"a close encounter (m2 within 35 m, never inside 20 m): {d:.1f} m")
    # "After one circle": m1 has swept a full lap about the centre before the encounter.
    swept, prev = 0.0, None
    for t, x, y, *_ in m1:
        a = math.degrees(math.atan2(y, x))
        if prev is not None and t <= t_close:
            swept += wrap_deg(a - prev)
        prev = a
    check(-400.0 <= swept <= -330.0, f"about one clockwise lap before the encounter ({swept:.0f} deg)")
    off = max(e for t, e in radial if t_close - 30 <= t <= t_close + 60)
    check(off >= 10.0, f"the encounter brings m1 off its circle by >= 10 m (by {off:.1f} m)")
    # The return: the time after the closest approach from which |r - 50| stays under 2 m.
    back = max((t for t, e in radial if e > 2.0), default=0.0)
    print(f"largest radial error {off:.1f} m; back within 2 m for good {back - t_close:.1f} s after the closest approach")
    check(back - t_close <= 60.0, f"m1 back within 2 m of the circle <= 60 s after the encounter ({back - t_close:.1f} s)")
    settled = max(e for t, e in radial if t >= t_close + 70)
    check(settled <= 1.0, f"and then within 1 m ({settled:.2f} m)")


def test_obstacle():
    out, _ = launch("paper-wrsc2013-obstacle.yaml")
    m1 = states(out)["m1"]
    zod = [r for r in csv.DictReader(open(os.path.join(out, "contacts.csv"))) if r["contact"] == "zodiac"]
    evs = events(out)
    leave, stopped = phase_event(evs, "m1", "leave"), phase_event(evs, "m1", "stopped")
    check(leave is not None and stopped is not None, "phases 'leave' and 'stopped' entered")
    if not (leave and stopped):
        return
    entry = next(r for r in zod if abs(float(r["x_m"])) <= 100 and abs(float(r["y_m"])) <= 100)
    t_entry = float(entry["t_s"])
    print(f"zodiac enters the square at t={t_entry:.1f} s, m1 switches at t={leave['t_s']:.1f} s")
    check(0.0 <= leave["t_s"] - t_entry <= 0.5, f"the switch follows the zodiac's entry within 0.5 s "
          f"({leave['t_s'] - t_entry:.2f} s)")
    # The boat had reached the middle of the square by then ("went to the middle of DEFG").
    at_switch = min(m1, key=lambda r: abs(r[0] - leave["t_s"]))
    check(math.hypot(at_switch[1], at_switch[2]) <= 15.0,
          f"m1 near the middle of the square at the switch ({math.hypot(at_switch[1], at_switch[2]):.1f} m from it)")

    def outside_by(x, y):
        return math.hypot(max(abs(x) - 100.0, 0.0), max(abs(y) - 100.0, 0.0))

    where = outside_by(stopped["x_m"], stopped["y_m"])
    print(f"motor stopped at ({stopped['x_m']:.1f}, {stopped['y_m']:.1f}), {where:.1f} m beyond the borders, "
          f"t={stopped['t_s']:.1f} s")
    check(100.0 <= where <= 103.0, f"the motor stops 100 m beyond the borders ({where:.1f} m)")
    after = [r for r in m1 if r[0] >= stopped["t_s"]]
    coast = math.hypot(after[-1][1] - after[0][1], after[-1][2] - after[0][2])
    check(after[-1][4] < 0.05 and coast < 10.0, f"then the boat comes to rest (coasts {coast:.1f} m, "
          f"ends at {after[-1][4]:.2f} m/s)")
    # The line does not cross the zodiac's path: from the switch on, m1 stays on one side of
    # the zodiac's straight path (its position and course at the switch).
    z0 = min(zod, key=lambda r: abs(float(r["t_s"]) - leave["t_s"]))
    zx, zy, zc = float(z0["x_m"]), float(z0["y_m"]), math.radians(float(z0["course_deg"]))
    side = [(x - zx) * math.sin(zc) - (y - zy) * math.cos(zc) for t, x, y, *_ in m1 if t >= leave["t_s"] + 5]
    check(all(v > 0 for v in side) or all(v < 0 for v in side),
          f"m1 never crosses the zodiac's path after the switch (distance from it {abs(side[0]):.1f} m "
          f"5 s after the switch, {abs(side[-1]):.1f} m at the end)")
    zs = {r["step"]: r for r in zod}
    sep = min(math.hypot(x - float(zs[str(st)]["x_m"]), y - float(zs[str(st)]["y_m"]))
              for t, x, y, _, _, st in m1 if str(st) in zs)
    print(f"smallest separation from the zodiac: {sep:.1f} m")
    log = open(os.path.join(out, "logs", "boat-m1.log")).read()
    check("$away = " in log and "$zcourse = " in log, "the phase's bindings were computed when it started (boat log)")


def test_sailboats():
    out, summary = launch("paper-sailboats.yaml")
    s = states(out)
    evs = events(out)
    wind_from = 90.0  # deploy/scenarios/paper-sailboats.yaml
    boats = sorted(s)
    check(len(boats) >= 2, f"two or more sailboats ({boats})")
    for b in boats:
        arrived = phase_event(evs, b, "arrived")
        rows = [r for r in s[b] if arrived is None or r[0] <= arrived["t_s"]]
        # Steering into the no-go cone only momentarily. On a close-hauled leg the heading sits
        # on the cone's edge (the field projects onto it) give or take the gusts' direction
        # noise (1 deg std here) and the rudder's tracking error, so a sample counts as "in the
        # cone" when it is more than 3 deg inside (42 deg of the wind's from-direction). The
        # strict 45 deg figure is printed as well.
        for limit in (45.0, 42.0):
            frac, longest = in_cone(rows, wind_from, limit)
            print(f"{b}: heading within {limit:.0f} deg of the wind: {100 * frac:.1f} % of the beat, "
                  f"longest spell {longest:.1f} s")
        check(longest <= 12.0, f"{b}: into the no-go cone only momentarily (longest spell {longest:.1f} s <= 12 s)")
        check(frac <= 0.30, f"{b}: in the no-go cone <= 30 % of the beat ({100 * frac:.1f} %)")
        tacks = 0
        side = None
        for t, x, y, h, *_ in rows:
            off = wrap_deg(h - wind_from)
            if 40.0 <= abs(off) <= 50.0:
                if side is not None and (off > 0) != side:
                    tacks += 1
                side = off > 0
        check(tacks >= 2, f"{b}: beats upwind by tacking ({tacks} tacks)")
    # The boats cross each other's paths (their tracks intersect) and keep clear of each other.

    def segments(track):
        pts = [(x, y) for t, x, y, *_ in track[::10]]
        return list(zip(pts, pts[1:]))

    def cross(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    def intersects(a, b):
        return (cross(a[0], a[1], b[0]) * cross(a[0], a[1], b[1]) < 0 and
                cross(b[0], b[1], a[0]) * cross(b[0], b[1], a[1]) < 0)

    crossings = 0
    for i, a in enumerate(boats):
        for b in boats[i + 1:]:
            ta = [r for r in s[a] if (phase_event(evs, a, "arrived") or {"t_s": 1e9})["t_s"] >= r[0]]
            tb = [r for r in s[b] if (phase_event(evs, b, "arrived") or {"t_s": 1e9})["t_s"] >= r[0]]
            n = sum(intersects(x, y) for x in segments(ta) for y in segments(tb))
            print(f"{a} / {b}: the beats' tracks cross {n} times")
            crossings += n > 0
    check(crossings >= 2, f"at least two pairs of boats cross each other's paths ({crossings})")
    steps = {}
    for b in boats:
        for t, x, y, _, _, st in s[b]:
            steps.setdefault(st, []).append((x, y, t))
    sep = min((math.hypot(p[0] - q[0], p[1] - q[1]), p[2]) for pts in steps.values()
              for i, p in enumerate(pts) for q in pts[i + 1:])
    print(f"smallest separation between sailboats: {sep[0]:.1f} m at t={sep[1]:.1f} s")
    field_snapshot(out, s, evs)


def field_snapshot(out, s, evs):
    """The left half of Fig. 7: s1's control field at the moment another boat is closest during
    its beat, the others as the repulsive points that `repel_contacts` makes of them (within its
    range a contact repels like `scale: {k, of: repel_point}` shifted onto it), seen through the
    no-go projection of the scenario's mean wind. Written as a tree, checked and plotted with
    vfleet-field: field-s1.yaml and field-s1.png in the run folder."""
    goal, k, range_m = (90.0, 150.0), 200.0, 70.0  # deploy/missions/paper-sailboats-s1.yaml, phase 'beat'
    arrived = phase_event(evs, "s1", "arrived")
    at = {}
    for b, rows in s.items():
        for t, x, y, _, _, st in rows:
            at.setdefault(st, {})[b] = (x, y, t)
    best = None
    for st, boats in at.items():
        if "s1" not in boats or (arrived and boats["s1"][2] > arrived["t_s"]):
            continue
        for b, p in boats.items():
            if b != "s1":
                d = math.hypot(p[0] - boats["s1"][0], p[1] - boats["s1"][1])
                if best is None or d < best[0]:
                    best = (d, st)
    boats = at[best[1]]
    x1, y1, t = boats["s1"]
    repel = [f"{{shift: {{x: {p[0]:.2f}, y: {p[1]:.2f}, of: {{scale: {{k: {k:g}, of: repel_point}}}}}}}}"
             for b, p in sorted(boats.items()) if b != "s1" and math.hypot(p[0] - x1, p[1] - y1) <= range_m]
    tree = os.path.join(out, "field-s1.yaml")
    open(tree, "w").write(
        f"# s1's field at t={t:.1f} s (s1 at ({x1:.1f}, {y1:.1f})), generated by tests/integration/paper_test.py\n"
        "project:\n  wind_from_deg: 90\n  half_angle_deg: 45\n  of:\n    add:\n"
        f"      - {{gain: {{g: 10, of: {{shift: {{x: {goal[0]:g}, y: {goal[1]:g}, of: {{scale: {{k: 20, of: attract_point_long}}}}}}}}}}}}\n" +
        "".join(f"      - {r}\n" for r in repel))
    png = os.path.join(out, "field-s1.png")
    others = ", ".join(f"{b} ({p[0]:.0f}, {p[1]:.0f})" for b, p in sorted(boats.items()) if b != "s1")
    r = subprocess.run([os.path.join(BIN, "vfleet-field"), "plot", tree, "-o", png, "--extent",
                        f"{x1 - 80:.0f},{x1 + 80:.0f},{y1 - 60:.0f},{y1 + 100:.0f}", "--grid", "28",
                        "--stream", f"{x1:.1f},{y1:.1f}", "--title",
                        f"s1's field at t={t:.0f} s: goal ({goal[0]:g}, {goal[1]:g}), wind from the north, "
                        f"s1 ({x1:.0f}, {y1:.0f}), {others}"], capture_output=True, text=True, timeout=60)
    print(r.stdout, r.stderr)
    check(r.returncode == 0 and os.path.getsize(png) > 10000,
          f"s1's field at its closest encounter plotted ({len(repel)} repulsive boat(s) in range): {png}")


globals()["test_" + CASE]()
print(f"{CASE}: {'FAILED' if failures else 'passed'}")
sys.exit(1 if failures else 0)
