#!/usr/bin/env python3
"""A thousand AIS targets in real time: 50 boats (half motorboats, half sailboats) crossing a ring
at a 10 Hz control rate with `clock: realtime`, among 1000 vessels heard from a real-rate NMEA feed
over UDP on 127.0.0.1 (`vfleet-ais simulate`: class A and B mixed, about 300 sentences a second,
from a seed), every service its own process over DDS on loopback. The same fleet without the feed
runs first, as the baseline.

Prints: late steps, AIS contacts in the lists, sentences sent, CPU time and peak memory per
process, and the CPU a boat and the broadcaster spend per simulated second, with and without the
feed. Then the same feed once more with a contact range (scenario ais.range_m, RANGE_M metres):
each boat gets only the reports within it, in a list of its own, and the figures of that run
next to those of the run where every boat heard every vessel.

Usage: ais_sea.py BIN_DIR WORK_DIR [SIM_SECONDS] [BOATS] [VESSELS] [RANGE_M]
"""
import os
import re
import subprocess
import sys

from ring_fleet import print_comparison, ring_fleet, ring_radius, run_figures

BIN, WORK = sys.argv[1], sys.argv[2]
SIM_S = float(sys.argv[3]) if len(sys.argv) > 3 else 60
BOATS = int(sys.argv[4]) if len(sys.argv) > 4 else 50
VESSELS = int(sys.argv[5]) if len(sys.argv) > 5 else 1000
RANGE_M = float(sys.argv[6]) if len(sys.argv) > 6 else 500
PORT = 29400


def run(name, feed, domain, range_m=0):
    os.makedirs(WORK, exist_ok=True)
    path = os.path.join(WORK, name + ".yaml")
    lines = ring_fleet(name, BOATS, "realtime", SIM_S)
    if feed:
        lines.append(f"ais: {{udp_port: {PORT}, stale_after_s: 60{f', range_m: {range_m}' if range_m else ''}}}")
    open(path, "w").write("\n".join(lines) + "\n")
    out = os.path.join(WORK, name)
    print(f"{name}: {BOATS} boats{f', {VESSELS} AIS vessels over UDP' if feed else ''}"
          f"{f', each boat hearing those within {range_m:g} m' if range_m else ''}, {SIM_S:.0f} s in real time...",
          file=sys.stderr, flush=True)
    sim = None
    if feed:
        # The traffic covers the ring and beyond; the feed runs from before the fleet starts to
        # after it ends (the broadcaster hears it once its port is open).
        sim = subprocess.Popen([os.path.join(BIN, "vfleet-ais"), "simulate", "--vessels", str(VESSELS), "--seed", "1",
                                "--radius-m", str(ring_radius(BOATS) * 3), "--scenario", path,
                                "--udp", f"127.0.0.1:{PORT}"], stderr=subprocess.PIPE, text=True)
    try:
        subprocess.run([os.path.join(BIN, "vfleet-launch"), path, "--out", out, "--quiet", "--domain", str(domain)],
                       capture_output=True, text=True, timeout=int(SIM_S) * 4 + 600)
    finally:
        sent = None
        if sim:
            sim.terminate()
            log = sim.communicate(timeout=30)[1]
            total = re.findall(r"\] (\d+) sentences sent", log)
            rates = [int(r) for r in re.findall(r"\((\d+) a second\)", log)]
            sent = (int(total[-1]) if total else None, sum(rates) / len(rates) if rates else None)
    return out, sent


def own_list_sizes(out):
    """The contacts in the boats' own lists (vfleet-record export of vf_boat_contacts): the mean
    and the largest number a boat held in one step; None without such lists."""
    r = subprocess.run([os.path.join(BIN, "vfleet-record"), "export", os.path.join(out, "run.mcap"), "--topic",
                        "vf_boat_contacts", "--csv"], capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        return None
    lines = r.stdout.splitlines()
    if not lines:
        return None
    header = lines[0].split(",")
    step, recipient = header.index("step"), header.index("recipient")
    per = {}
    for line in lines[1:]:
        cols = line.split(",")
        key = (cols[recipient], cols[step])
        per[key] = per.get(key, 0) + 1
    return (sum(per.values()) / len(per), max(per.values())) if per else (0.0, 0)


def figures(out):
    f = run_figures(out)
    # AIS contacts per step, as the launcher recorded the lists (contacts.csv): the most at once.
    per_step = {}
    with open(os.path.join(out, "contacts.csv")) as rows:
        next(rows)
        for row in rows:
            cols = row.split(",", 3)
            if cols[2] == "ais":
                per_step[cols[0]] = per_step.get(cols[0], 0) + 1
    f["ais"] = max(per_step.values()) if per_step else 0
    return f


def main():
    base, _unused = run("ais-sea-baseline", False, 197)
    busy, sent = run("ais-sea", True, 198)
    fb, fs = figures(base), figures(busy)
    print(f"\nA thousand AIS targets in real time: {BOATS} boats at 10 Hz, {SIM_S:.0f} s")
    print(f"{'':<40} {'no feed':>10} {f'{VESSELS} vessels':>14} {'ratio':>6}")
    print_comparison((("late steps", "late"), ("simulated s", "sim_s"), ("AIS contacts in a step's lists (max)", "ais"),
                      ("collisions (the ships do not avoid)", "collisions"),
                      ("CPU s per boat (mean)", "boat_cpu"), ("CPU s per boat (max)", "boat_cpu_max"),
                      ("RSS MB per boat", "boat_mb"), ("CPU s physics", "physics_cpu"),
                      ("CPU s broadcaster", "ais_cpu"), ("RSS MB broadcaster", "ais_mb"), ("CPU s recorder", "record_cpu")),
                     fb, fs, 38, 10)
    per = lambda f, k: 100 * f[k] / max(f["sim_s"], 1e-9)
    print(f"  a boat's CPU: {per(fb, 'boat_cpu'):.1f} % of a core without the feed, {per(fs, 'boat_cpu'):.1f} % with it;"
          f" the broadcaster's: {per(fb, 'ais_cpu'):.1f} % and {per(fs, 'ais_cpu'):.1f} %")
    total, rate = sent
    print(f"  the feed: {total} sentences sent, {rate:.0f} a second" if rate else f"  the feed: {total} sentences sent")
    ok = fs["late"] == 0 and fb["late"] == 0 and fs["ais"] >= VESSELS
    print("RESULT:", f"{VESSELS} AIS vessels in the lists, no step late" if ok else "NOT MET")

    near_out, _unused = run("ais-sea-near", True, 199, RANGE_M)
    fn = figures(near_out)
    sizes = own_list_sizes(near_out)
    print(f"\nThe same feed with a contact range of {RANGE_M:g} m: each boat gets the reports within it")
    print(f"{'':<40} {'every contact':>13} {f'within {RANGE_M:g} m':>14} {'ratio':>6}")
    print_comparison((("late steps", "late"), ("CPU s per boat (mean)", "boat_cpu"), ("CPU s per boat (max)", "boat_cpu_max"),
                      ("RSS MB per boat", "boat_mb"), ("CPU s physics", "physics_cpu"),
                      ("CPU s broadcaster", "ais_cpu"), ("CPU s recorder", "record_cpu")),
                     fs, fn, 38, 13)
    if sizes:
        print(f"  contacts in a boat's own list: {sizes[0]:.1f} a step on average, {sizes[1]} at most"
              f" (every contact's list: {fs['ais']} AIS vessels)")
    print(f"  a boat's CPU: {per(fs, 'boat_cpu'):.1f} % of a core hearing every vessel, {per(fn, 'boat_cpu'):.1f} % within"
          f" {RANGE_M:g} m (without the feed: {per(fb, 'boat_cpu'):.1f} %)")
    print("RESULT:", "no step late with the range" if fn["late"] == 0 else "NOT MET: late steps with the range")


main()
