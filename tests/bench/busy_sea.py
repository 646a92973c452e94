#!/usr/bin/env python3
"""A busy sea in real time: 50 boats (half motorboats, half sailboats) crossing a ring among 500
moving obstacles, at a 10 Hz control rate with `clock: realtime`, every service its own process
over DDS on loopback. 550 contacts are more than one contact list carries (256): the broadcaster
sends each step in pages.

Prints: late steps (physics fell more than a period behind the wall clock), the contact lists'
pages and overflow, whether each boat saw its true nearest contact (every boat status checked
against the truth: the obstacles' scripted positions and the fleet's states of the same step),
and CPU time and peak memory per process, against the same fleet among 2 obstacles (the
baseline, run first).

Usage: busy_sea.py BIN_DIR WORK_DIR [SIM_SECONDS] [BOATS] [OBSTACLES]
"""
import csv
import math
import os
import re
import subprocess
import sys
from collections import defaultdict

from ring_fleet import print_comparison, ring_fleet, ring_obstacles, run_figures

BIN, WORK = sys.argv[1], sys.argv[2]
SIM_S = float(sys.argv[3]) if len(sys.argv) > 3 else 60
BOATS = int(sys.argv[4]) if len(sys.argv) > 4 else 50
OBSTACLES = int(sys.argv[5]) if len(sys.argv) > 5 else 500


def scenario(name, boats, obstacles):
    return "\n".join(ring_fleet(name, boats, "realtime", SIM_S) + ring_obstacles(boats, obstacles)) + "\n"


def run(name, boats, obstacles, domain):
    os.makedirs(WORK, exist_ok=True)
    path = os.path.join(WORK, name + ".yaml")
    open(path, "w").write(scenario(name, boats, obstacles))
    out = os.path.join(WORK, name)
    print(f"{name}: {boats} boats, {obstacles} obstacles, {SIM_S:.0f} s in real time...", file=sys.stderr, flush=True)
    subprocess.run([os.path.join(BIN, "vfleet-launch"), path, "--out", out, "--quiet", "--domain", str(domain)],
                   capture_output=True, text=True, timeout=int(SIM_S) * 4 + 600)
    return out


def nearest_seen(out):
    """Each boat status's nearest contact against the truth of its step."""
    truth = defaultdict(list)  # step -> [(id, x, y)]
    with open(os.path.join(out, "contacts.csv")) as f:
        for r in csv.DictReader(f):
            if r["source"] == "scripted":
                truth[round(float(r["t_s"]) * 10)].append((r["contact"], float(r["x_m"]), float(r["y_m"])))
    fleet = defaultdict(list)
    with open(os.path.join(out, "states.csv")) as f:
        for r in csv.DictReader(f):
            fleet[int(r["step"])].append((r["vehicle"], float(r["x_m"]), float(r["y_m"])))
    checked = agreed = 0
    worst = 0.0
    with open(os.path.join(out, "statuses.csv")) as f:
        for s in csv.DictReader(f):
            step = round(float(s["t_s"]) * 10)
            if step == 0 or step not in fleet or step not in truth:
                continue
            me = next((p for p in fleet[step] if p[0] == s["vehicle"]), None)
            if me is None:
                continue
            others = [p for p in fleet[step] if p[0] != me[0]] + truth[step]
            best = min(others, key=lambda p: math.hypot(p[1] - me[1], p[2] - me[2]))
            true_m = math.hypot(best[1] - me[1], best[2] - me[2])
            checked += 1
            seen_m = float(s["nearest_m"])
            # The boat may carry a list of the step before on (a real-time run takes the newest
            # it has): within a step's travel of the truth, as close as it, or the same vessel.
            ok = s["nearest_contact"] == best[0] or abs(seen_m - true_m) <= 0.7
            agreed += ok
            worst = max(worst, abs(seen_m - true_m))
    return checked, agreed, worst


def figures(out):
    f = run_figures(out)
    f["overflow"] = "overflow" in f["ais_log"]
    f["pages"] = re.findall(r"(\d+ contacts in \d+ pages per step)", f["ais_log"])[:1]
    return f


def main():
    base = run("busy-sea-baseline", BOATS, 2, 195)
    busy = run("busy-sea", BOATS, OBSTACLES, 196)
    fb, fs = figures(base), figures(busy)
    checked, agreed, worst = nearest_seen(busy)
    print(f"\nA busy sea in real time: {BOATS} boats at 10 Hz, {SIM_S:.0f} s")
    print(f"{'':<34} {'2 obstacles':>12} {f'{OBSTACLES} obstacles':>14} {'ratio':>6}")
    print_comparison((("late steps", "late"), ("simulated s", "sim_s"), ("CPU s per boat (mean)", "boat_cpu"),
                      ("CPU s per boat (max)", "boat_cpu_max"), ("RSS MB per boat", "boat_mb"),
                      ("CPU s physics", "physics_cpu"), ("CPU s broadcaster", "ais_cpu"), ("RSS MB broadcaster", "ais_mb")),
                     fb, fs, 32, 12)
    cpu_per_sim_s = fs["boat_cpu"] / max(fs["sim_s"], 1e-9)
    print(f"  a boat's CPU per simulated second: {cpu_per_sim_s * 1000:.1f} ms "
          f"({100 * cpu_per_sim_s:.1f} % of a core); the broadcaster's: {100 * fs['ais_cpu'] / max(fs['sim_s'], 1e-9):.1f} %")
    print(f"  contact lists: {fs['pages'][0] if fs['pages'] else 'pages not logged'}; overflow: {'yes' if fs['overflow'] else 'none'}")
    print(f"  nearest contact seen by the boats: {agreed} of {checked} statuses agree with the truth "
          f"(worst distance error {worst:.2f} m)")
    ok = fs["late"] == 0 and checked > 0 and agreed == checked
    print("RESULT:", "every boat saw its nearest contact, no step late" if ok else "NOT MET")


main()
