#!/usr/bin/env python3
"""Integration tests of predictive avoidance under the passing rules (predict_contacts and
colregs, docs/conventions.md "Predicted encounters"): real processes over this build's DDS on
loopback, lock-step, one DDS domain per case.

  head_on       scenarios/encounter-head-on.yaml       rule 14: two boats dead on, port to port
  crossing      scenarios/encounter-crossing.yaml      rule 15: a ferry from starboard, passed astern
  overtaking    scenarios/encounter-overtaking.yaml    rule 13: a slow barge ahead, overtaken clear
  obstacle_5mps scenarios/encounter-obstacle-5mps.yaml the obstacle grid's 5 m/s head-on case
  in_irons      scenarios/encounter-in-irons.yaml      a sailboat steered dead upwind: in irons
  tack_choice   scenarios/encounter-tack-open.yaml     a sailboat takes the tack away from a moored
                (and -tack-nearer.yaml, the control)   vessel (project_wind open_tack_s)
  intent        scenarios/encounter-intent.yaml        a peer's turn seen when it is decided (its
                (and -intent-hidden.yaml, the control) intent), not once its velocity shows it
                                                       reported, the mission's escape taken

Each case requires every check of its scenario to pass (no collision, separations) and checks
from states.csv and contacts.csv the manoeuvre the rule asks for, which the paper's reactive
field does not make (README, "Predictive avoidance").

Usage: encounter_test.py BIN_DIR SOURCE_DIR WORK_DIR CASE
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
SCENARIOS = os.path.join(SRC, "tests/integration/scenarios")
DOMAIN = {"head_on": 153, "crossing": 154, "overtaking": 155, "obstacle_5mps": 156, "in_irons": 157,
          "tack_choice": 158, "intent": 178}[CASE]
failures = []


def check(condition, what):
    print(("PASS " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


def launch(scenario):
    out = os.path.join(WORK, "encounter-" + CASE + "-" + os.path.splitext(scenario)[0])
    shutil.rmtree(out, ignore_errors=True)
    run = subprocess.run([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, scenario), "--out", out,
                          "--domain", str(DOMAIN), "--quiet", "--no-record"], capture_output=True, text=True,
                         timeout=300)
    print(run.stdout[-3000:], run.stderr[-2000:], sep="\n")
    summary = json.load(open(os.path.join(out, "summary.json")))
    check(run.returncode == 0, f"vfleet-launch exits 0 (got {run.returncode})")
    for c in summary["checks"]:
        check(c["passed"], f"check '{c['name']}': {c['detail']}")
    return out


def tracks(out):
    """{name: {t: (x, y)}} for the boats (states.csv) and the contacts (contacts.csv)."""
    by = {}
    for r in csv.DictReader(open(os.path.join(out, "states.csv"))):
        by.setdefault(r["vehicle"], {})[round(float(r["t_s"]), 1)] = (float(r["x_m"]), float(r["y_m"]))
    for r in csv.DictReader(open(os.path.join(out, "contacts.csv"))):
        by.setdefault(r["contact"], {})[round(float(r["t_s"]), 1)] = (float(r["x_m"]), float(r["y_m"]))
    return by


def closest(t, a, b):
    """(distance, time) of the closest approach of a and b."""
    return min((math.dist(t[a][k], t[b][k]), k) for k in set(t[a]) & set(t[b]))


if CASE == "head_on":
    t = tracks(launch("encounter-head-on.yaml"))
    d, at = closest(t, "m1", "m2")
    print(f"closest approach {d:.1f} m at t = {at} s: m1 {t['m1'][at]}, m2 {t['m2'][at]}")
    # Both turned to starboard: eastbound m1 is south of westbound m2 as they pass.
    check(t["m1"][at][1] < t["m2"][at][1], "m1 and m2 pass port to port (each turned to starboard)")
    end = max(t["m1"])
    check(t["m1"][end][0] > 100 and t["m2"][end][0] < -100, "both carry on past each other along their line")
elif CASE == "crossing":
    t = tracks(launch("encounter-crossing.yaml"))
    d, at = closest(t, "m1", "ferry")
    print(f"closest approach {d:.1f} m at t = {at} s: m1 {t['m1'][at]}, ferry {t['ferry'][at]}")
    # Where m1 crosses the ferry's track (x = 0), the ferry is already north of it: astern.
    crossing = min(k for k, (x, _) in t["m1"].items() if x >= 0)
    m1_y, ferry_y = t["m1"][crossing][1], t["ferry"][crossing][1]
    print(f"m1 crosses the ferry's track at t = {crossing} s at y = {m1_y:.1f}, the ferry at y = {ferry_y:.1f}")
    check(ferry_y - m1_y > 10, "m1 gives way: it crosses the ferry's track astern of it")
elif CASE == "overtaking":
    t = tracks(launch("encounter-overtaking.yaml"))
    d, at = closest(t, "m1", "barge")
    print(f"closest approach {d:.1f} m at t = {at} s")
    end = max(set(t["m1"]) & set(t["barge"]))
    ahead = t["m1"][end][0] - t["barge"][end][0]
    print(f"at t = {end} s m1 is {ahead:.1f} m ahead of the barge")
    check(ahead > 50, "m1 overtakes the barge and gets well past it (not held astern of it)")
elif CASE == "obstacle_5mps":
    t = tracks(launch("encounter-obstacle-5mps.yaml"))
    d, at = closest(t, "m1", "zodiac")
    print(f"closest approach {d:.1f} m at t = {at} s")
    check(d >= 25, f"the 5 m/s zodiac head on is passed at 25 m or more ({d:.1f} m)")
elif CASE == "in_irons":
    out = launch("encounter-in-irons.yaml")
    events = [json.loads(line) for line in open(os.path.join(out, "events.jsonl"))]
    irons = [e for e in events if e["kind"] == "dead_end" and e["other"] == "in_irons"]
    check(len(irons) >= 1 and irons[0]["subject"] == "s1", f"s1 reports the dead end 'in_irons' ({irons[:1]})")
    statuses = list(csv.DictReader(open(os.path.join(out, "statuses.csv"))))
    check(any(r["dead_end"] == "in_irons" for r in statuses), "s1's status carries the flag 'in_irons'")
    phases = [e for e in events if e["kind"] == "phase_change" and e["other"] == "tack-away"]
    # The detector names the dead end once the boat has been in irons for 10 s; the mission's
    # condition (no for_s) holds from then: the escape is taken at the next step.
    check(bool(irons) and bool(phases) and irons[0]["t_s"] <= phases[0]["t_s"] <= irons[0]["t_s"] + 1,
          "the mission's escape (phase 'tack-away') is taken as the dead end is reported")
    rows = [r for r in csv.DictReader(open(os.path.join(out, "states.csv"))) if r["vehicle"] == "s1"]
    last = rows[-1]
    heading_error = abs((float(last["heading_deg"]) - 120 + 180) % 360 - 180)
    print(f"at the end: {float(last['speed_mps']):.2f} m/s, heading {float(last['heading_deg']):.1f} deg")
    check(float(last["speed_mps"]) > 2 and heading_error < 15, "s1 got out: sailing its reach (120 deg) at > 2 m/s")
elif CASE == "tack_choice":
    # Where s1 is 30 s in: the control (the paper's projection) beats up the nearer tack, to the
    # north-west and towards the moored vessel; open_tack_s takes the north-east tack.
    def at_30s(scenario):
        return tracks(launch(scenario))["s1"][30.0]
    nearer, opened = at_30s("encounter-tack-nearer.yaml"), at_30s("encounter-tack-open.yaml")
    print(f"s1 at 30 s: nearer tack {nearer}, open_tack_s {opened}")
    check(nearer[0] < -10 and nearer[1] > 10, f"the control beats up the north-west tack ({nearer})")
    check(opened[0] > 10 and opened[1] > 10, f"with open_tack_s s1 beats up the north-east tack, away from the vessel ({opened})")
elif CASE == "intent":
    # m2 decides its turn south at 30 s. Seeing its intent, m1's cpa condition holds at the next
    # step (physics passes the intent on with the state after the command); the control, where
    # m2 keeps it to itself, waits for m2's velocity to swing round.
    def entered(out, boat, phase):
        for line in open(os.path.join(out, "events.jsonl")):
            e = json.loads(line)
            if e["kind"] == "phase_change" and e["subject"] == boat and e["other"] == phase:
                return e["t_s"]
        return None
    shared, hidden = launch("encounter-intent.yaml"), launch("encounter-intent-hidden.yaml")
    turns = [entered(out, "m2", "south") for out in (shared, hidden)]
    holds = [entered(out, "m1", "hold") for out in (shared, hidden)]
    print(f"m2 turns at {turns} s, m1 holds at {holds} s (intent shared, hidden)")
    check(None not in turns and None not in holds, "both runs have m2's turn and m1's hold")
    if None not in turns and None not in holds:
        check(abs(turns[0] - turns[1]) < 1e-6, "m2 turns at the same time in both runs")
        check(0 < holds[0] - turns[0] <= 0.25, f"with the intent m1 holds within 0.25 s of m2's turn ({holds[0] - turns[0]:.2f} s)")
        check(holds[1] - turns[1] >= 1.0, f"without it, only once m2's velocity shows the turn ({holds[1] - turns[1]:.2f} s)")
else:
    sys.exit(f"unknown case {CASE}")

print(f"{CASE}: {'FAILED' if failures else 'passed'}")
sys.exit(1 if failures else 0)
