#!/usr/bin/env python3
"""What recording costs: the benchmark fleet (tests/bench/ring_fleet.py) of 10 boats in lock-step
at 10 Hz, with vfleet-launch's recording (run.mcap) and without (--no-record), alternated in the
same run so that both see the same machine. Per variant: the wall time of stepping (physics' own
count) and of the whole launch, the recorder's CPU; then the ratio recorded / plain, and the
file's size per boat-hour, zstd-compressed as written and uncompressed (vfleet-record info).

Usage: record_cost.py WORK_DIR SIM_SECONDS ROUNDS BIN_DIR [BIN_DIR ...]
"""
import json
import os
import re
import statistics
import subprocess
import sys
import time

from ring_fleet import ring_fleet, ring_radius

WORK, SIM_S, ROUNDS, BINS = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
BOATS = 10


def scenario():
    radius = ring_radius(BOATS)
    lines = ring_fleet("record-cost", BOATS, "lockstep", SIM_S)
    lines += ["obstacles:",
              f"  - {{id: zodiac, radius_m: 2.5, start: [{-radius}, 10], velocity: {{x_mps: 2, y_mps: 0}}}}"]
    return "\n".join(lines) + "\n"


def launch(bin_dir, path, out, record):
    start = time.monotonic()
    args = [os.path.join(bin_dir, "vfleet-launch"), path, "--out", out, "--quiet"] + ([] if record else ["--no-record"])
    subprocess.run(args, capture_output=True, text=True, timeout=1800)
    total = time.monotonic() - start
    log = open(os.path.join(out, "logs", "physics.log")).read()
    m = re.search(r"(\d+) steps in ([0-9.]+) s wall", log)
    summary = json.load(open(os.path.join(out, "summary.json")))
    return {"stepping_s": float(m.group(2)), "launch_s": total,
            "record_cpu_s": summary["processes"].get("record", {}).get("cpu_s", 0.0)}


def main():
    os.makedirs(WORK, exist_ok=True)
    path = os.path.join(WORK, "record-cost.yaml")
    open(path, "w").write(scenario())
    print(f"recording cost: {BOATS} boats, {SIM_S:.0f} s of lock-step at 10 Hz, {ROUNDS} rounds of plain/recorded")
    for bin_dir in BINS:
        runs = {False: [], True: []}
        for i in range(ROUNDS):
            for record in (False, True):
                out = os.path.join(WORK, f"{os.path.basename(os.path.dirname(bin_dir))}-{'rec' if record else 'plain'}-{i}")
                runs[record].append(launch(bin_dir, path, out, record))
        info = subprocess.run([os.path.join(bin_dir, "vfleet-record"), "info", os.path.join(out, "run.mcap")],
                              capture_output=True, text=True).stdout
        stored, plain = map(float, re.search(r"([0-9.]+) KiB stored, ([0-9.]+) KiB uncompressed", info).groups())
        size = os.path.getsize(os.path.join(out, "run.mcap"))
        messages = int(re.search(r"messages:\s+(\d+)", info).group(1))
        boat_hours = BOATS * SIM_S / 3600
        med = lambda rows, k: statistics.median(r[k] for r in rows)
        print(f"\n{bin_dir}")
        print(f"  {'':<10} {'stepping s (min-max)':>24} {'launch s':>9} {'recorder CPU s':>15}")
        for record in (False, True):
            rows = runs[record]
            print(f"  {'recorded' if record else 'plain':<10} {med(rows, 'stepping_s'):>9.2f} "
                  f"({min(r['stepping_s'] for r in rows):.2f}-{max(r['stepping_s'] for r in rows):.2f})     "
                  f"{med(rows, 'launch_s'):>9.2f} {med(rows, 'record_cpu_s'):>15.2f}")
        print(f"  recorded / plain: stepping {med(runs[True], 'stepping_s') / med(runs[False], 'stepping_s'):.3f}x, "
              f"launch {med(runs[True], 'launch_s') / med(runs[False], 'launch_s'):.3f}x  (target <= 1.05x)")
        print(f"  run.mcap: {messages} messages, {size / 1e6:.2f} MB; per boat-hour at 10 Hz: "
              f"{size / 1e6 / boat_hours:.1f} MB zstd, {plain * 1024 / 1e6 / boat_hours:.1f} MB uncompressed "
              f"(chunks {stored / plain:.2f} of their size)")


if __name__ == "__main__":
    main()
