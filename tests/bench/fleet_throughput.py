#!/usr/bin/env python3
"""Lock-step throughput of the whole fleet over DDS: 1, 10 and 30 boats (half motorboats, half
sailboats) crossing a ring, with two moving obstacles, at a 10 Hz control rate, without recording
(record_cost.py measures what the recorder adds). For each fleet:
simulated seconds per wall second of stepping (from vfleet-physics' own count, start-up and
shut-down excluded), and CPU time and peak resident memory per process (from vfleet-launch's
summary.json).

Usage: fleet_throughput.py BIN_DIR WORK_DIR [SIM_SECONDS] [FLEETS...]
With VFLEET_MIX_BIN=DIR (a build on the other DDS backend), every other boat and physics come
from DIR: a mixed-vendor fleet.
"""
import json
import os
import re
import subprocess
import sys

from ring_fleet import ring_fleet, ring_radius

BIN, WORK = sys.argv[1], sys.argv[2]
SIM_S = float(sys.argv[3]) if len(sys.argv) > 3 else 120
FLEETS = [int(n) for n in sys.argv[4:]] or [1, 10, 30]
MIX_BIN = os.environ.get("VFLEET_MIX_BIN")


def scenario(n):
    radius = ring_radius(n)
    lines = ring_fleet(f"throughput-{n}", n, "lockstep", SIM_S)
    lines += ["obstacles:",
              f"  - {{id: zodiac, radius_m: 2.5, start: [{-radius}, 10], velocity: {{x_mps: 2, y_mps: 0}}}}",
              f"  - {{id: tender, radius_m: 4, start: [10, {-radius}], velocity: {{x_mps: 0, y_mps: 1.5}}}}"]
    return "\n".join(lines) + "\n"


def main():
    os.makedirs(WORK, exist_ok=True)
    rows = []
    for n in FLEETS:
        path = os.path.join(WORK, f"throughput-{n}.yaml")
        open(path, "w").write(scenario(n))
        out = os.path.join(WORK, f"run-{n}")
        print(f"fleet of {n}: running {SIM_S:.0f} s of lock-step...", file=sys.stderr, flush=True)
        mix = []
        if MIX_BIN:
            mix = ["--bin", f"physics={os.path.join(MIX_BIN, 'vfleet-physics')}"]
            for i in range(1, n, 2):
                mix += ["--bin", f"boat-b{i}={os.path.join(MIX_BIN, 'vfleet-boat')}"]
        # The fleet alone: what recording adds is measured by record_cost.py.
        run = subprocess.run([os.path.join(BIN, "vfleet-launch"), path, "--out", out, "--quiet", "--no-record",
                              "--domain", str(100 + n), *mix], capture_output=True, text=True, timeout=1800)
        summary = json.load(open(os.path.join(out, "summary.json")))
        log = open(os.path.join(out, "logs", "physics.log")).read()
        m = re.search(r"(\d+) steps in ([0-9.]+) s wall", log)
        late = re.search(r"(\d+) late steps", log)
        steps, wall = int(m.group(1)), float(m.group(2))
        procs = summary["processes"]
        boats = [v for k, v in procs.items() if k.startswith("boat-")]
        rows.append({
            "boats": n, "steps": steps, "stepping_wall_s": wall, "sim_per_wall": steps * 0.1 / wall,
            "late_steps": int(late.group(1)) if late else -1,
            "physics_cpu_s": procs["physics"]["cpu_s"], "physics_rss_mb": procs["physics"]["max_rss_kb"] / 1024,
            "boat_cpu_s_mean": sum(b["cpu_s"] for b in boats) / len(boats),
            "boat_rss_mb_mean": sum(b["max_rss_kb"] for b in boats) / len(boats) / 1024,
            "ais_cpu_s": procs.get("ais", {}).get("cpu_s", 0), "shore_cpu_s": procs.get("shore", {}).get("cpu_s", 0),
            "collisions": sum(1 for c in summary["checks"] if not c["passed"]), "exit": run.returncode,
        })
    print("\nLock-step throughput at a 10 Hz control rate (simulated s per wall s of stepping), CPU and peak RSS per process")
    print(f"{'boats':>5} {'steps':>6} {'wall s':>7} {'sim/wall':>9} {'late':>5} {'physics cpu s':>13} {'physics MB':>10} "
          f"{'boat cpu s':>10} {'boat MB':>8} {'ais cpu s':>9} {'shore cpu s':>11}")
    for r in rows:
        print(f"{r['boats']:>5} {r['steps']:>6} {r['stepping_wall_s']:>7.2f} {r['sim_per_wall']:>8.1f}x {r['late_steps']:>5} "
              f"{r['physics_cpu_s']:>13.2f} {r['physics_rss_mb']:>10.1f} {r['boat_cpu_s_mean']:>10.2f} "
              f"{r['boat_rss_mb_mean']:>8.1f} {r['ais_cpu_s']:>9.2f} {r['shore_cpu_s']:>11.2f}")
    print("(boat columns: mean over the fleet's vfleet-boat processes; CPU includes start-up and discovery)")
    json.dump(rows, open(os.path.join(WORK, "throughput.json"), "w"), indent=2)


if __name__ == "__main__":
    main()
