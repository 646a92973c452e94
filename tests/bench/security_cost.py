#!/usr/bin/env python3
"""What DDS Security costs: the benchmark fleet (tests/bench/ring_fleet.py) of 1 and 10 boats in
lock-step, plain and then secure (a keystore from vfleet-keys, VFLEET_SECURITY) in the same run,
for each build given. Per fleet: the time from physics' participant up to a matched fleet with
every mission acknowledged (discovery, secure handshakes, the first transient-local samples),
the lock-step throughput (simulated s per wall s of stepping) and CPU per boat, and the ratios
secure / plain. Then the control loop's round trip through a real vfleet-boat (physics -> boat ->
physics, tests/bench/loop), plain and secure, for each build that has the benchmark built.

Usage: security_cost.py WORK_DIR SIM_SECONDS BIN_DIR [BIN_DIR ...]
"""
import json
import os
import re
import shutil
import subprocess
import sys
from datetime import datetime

WORK, SIM_S, BINS = sys.argv[1], sys.argv[2], sys.argv[3:]
FLEETS = (1, 10)
HERE = os.path.dirname(os.path.abspath(__file__))


def seconds_of_day(line):
    t = datetime.strptime(line.split()[0], "%H:%M:%S.%f")
    return t.hour * 3600 + t.minute * 60 + t.second + t.microsecond * 1e-6


def fleet_ready_s(run_dir):
    """From physics' "up on domain" to its "scenario ..." line (the fleet matched, missions acked)."""
    lines = open(os.path.join(run_dir, "logs", "physics.log")).read().splitlines()
    up = next(l for l in lines if "up on domain" in l)
    ready = next(l for l in lines if "scenario '" in l)
    return seconds_of_day(ready) - seconds_of_day(up)


def measure(bin_dir, work, secure_keys):
    env = dict(os.environ)
    env.pop("VFLEET_SECURITY", None)
    if secure_keys:
        env["VFLEET_SECURITY"] = secure_keys
    subprocess.run([sys.executable, os.path.join(HERE, "fleet_throughput.py"), bin_dir, work, SIM_S,
                    *map(str, FLEETS)], env=env, check=True, stdout=subprocess.DEVNULL)
    rows = json.load(open(os.path.join(work, "throughput.json")))
    for r in rows:
        r["ready_s"] = fleet_ready_s(os.path.join(work, f"run-{r['boats']}"))
    return {r["boats"]: r for r in rows}


def main():
    os.makedirs(WORK, exist_ok=True)
    keys = os.path.join(WORK, "keys")
    shutil.rmtree(keys, ignore_errors=True)
    ids = ",".join(f"b{i}" for i in range(max(FLEETS)))
    subprocess.run([os.path.join(BINS[0], "vfleet-keys"), "init", keys, "--ids", ids], check=True,
                   stdout=subprocess.DEVNULL)
    print(f"DDS Security cost: lock-step fleets at 10 Hz, {SIM_S} s simulated, plain then secure in this run")
    print(f"{'build':<22} {'boats':>5} {'ready s plain':>13} {'secure':>7} {'x':>6}   {'sim/wall plain':>14} "
          f"{'secure':>7} {'x':>6}   {'CPU/boat plain':>14} {'secure':>7} {'x':>6}")
    for bin_dir in BINS:
        name = os.path.basename(os.path.dirname(os.path.abspath(bin_dir)))
        plain = measure(bin_dir, os.path.join(WORK, name + "-plain"), None)
        secure = measure(bin_dir, os.path.join(WORK, name + "-secure"), keys)
        for n in FLEETS:
            p, s = plain[n], secure[n]
            print(f"{name:<22} {n:>5} {p['ready_s']:>13.2f} {s['ready_s']:>7.2f} {s['ready_s'] / p['ready_s']:>5.2f}x   "
                  f"{p['sim_per_wall']:>13.1f}x {s['sim_per_wall']:>6.1f}x {s['sim_per_wall'] / p['sim_per_wall']:>5.2f}x   "
                  f"{p['boat_cpu_s_mean']:>14.2f} {s['boat_cpu_s_mean']:>7.2f} "
                  f"{s['boat_cpu_s_mean'] / p['boat_cpu_s_mean']:>5.2f}x")
    print("(ready: physics' participant up to the fleet matched with every mission acknowledged; "
          "CPU per boat includes start-up)")
    print()
    print(f"{'control loop, 5000 round trips':<32} {'p50 us plain':>12} {'secure':>7} {'x':>6}   "
          f"{'p99 us plain':>12} {'secure':>7} {'x':>6}")
    for k, bin_dir in enumerate(BINS):
        bench = os.path.join(os.path.dirname(os.path.abspath(bin_dir)), "tests", "bench", "vfleet-bench-loop")
        name = os.path.basename(os.path.dirname(os.path.abspath(bin_dir)))
        if not os.path.exists(bench):
            print(f"{name:<32} (no {bench}: built with VFLEET_BUILD_BENCHMARKS=ON only)")
            continue
        figures = []
        for secure in (None, keys):
            env = dict(os.environ)
            env.pop("VFLEET_SECURITY", None)
            if secure:
                env["VFLEET_SECURITY"] = secure
            out = subprocess.run([bench, "--boat", os.path.join(bin_dir, "vfleet-boat"), "--round-trips", "5000",
                                  "--domain", str(193 + k)], env=env, capture_output=True, text=True,
                                 timeout=600).stdout
            m = re.search(r"p50 ([0-9.]+) +p90 [0-9.]+ +p99 ([0-9.]+)", out)
            figures.append((float(m.group(1)), float(m.group(2))))
        (p50, p99), (s50, s99) = figures
        print(f"{name:<32} {p50:>12.1f} {s50:>7.1f} {s50 / p50:>5.2f}x   {p99:>12.1f} {s99:>7.1f} {s99 / p99:>5.2f}x")


if __name__ == "__main__":
    main()
