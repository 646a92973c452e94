#!/usr/bin/env python3
"""vfleet-launch SCENARIO --check: the scenario and its missions checked, what the run would be
printed (every boat with its kind and mission phases, the obstacles, the checks, the processes),
exit 0; a broken scenario is exit 2 with the mistake's path; nothing is started and no run folder
is made either way.

Usage: launch_check_test.py VFLEET_LAUNCH
"""
import os
import random
import subprocess
import sys
import tempfile

launch = sys.argv[1]
failures = []


def check(what, ok, detail=""):
    print(("PASS " if ok else "FAIL ") + what)
    if not ok:
        failures.append(f"{what}: {detail}")


def run(args):
    return subprocess.run([launch, *args], capture_output=True, text=True, timeout=30, stdin=subprocess.DEVNULL)


tmp = tempfile.mkdtemp(prefix="vfleet-launch-check-")
rng = random.Random(7)
boats = []
for i in range(rng.randint(3, 6)):
    kind = rng.choice(["sailboat", "motorboat"])
    phases = [f"p{i}{k}" for k in range(rng.randint(1, 3))]
    boats.append((f"b{i}", kind, phases))
lines = ["name: checked", "wind: {from_deg: 90, speed_mps: 4}",
         "clock: {mode: lockstep, period_s: 0.1, duration_s: 75}", "boats:"]
for bid, kind, phases in boats:
    spec = ", ".join(
        f"{{name: {p}, field: go_x" + (f", transitions: [{{when: {{time_in_phase_s: 5}}, goto: {phases[k + 1]}}}]"
                                       if k + 1 < len(phases) else "") + "}"
        for k, p in enumerate(phases))
    lines.append(f"  - {{id: {bid}, kind: {kind}, start: {{x: {rng.randint(-90, 90)}, y: 0}}, "
                 f"mission: {{name: m-{bid}, phases: [{spec}]}}}}")
lines += ["obstacles:", "  - {id: buoy, radius_m: 3, start: [0, 40]}",
          "checks:", "  - no_collision: {}", f"  - phase_reached: {{boat: b0, phase: {boats[0][2][-1]}}}"]
scenario = os.path.join(tmp, "checked.yaml")
with open(scenario, "w") as f:
    f.write("\n".join(lines) + "\n")
out_dir = os.path.join(tmp, "run")

r = run([scenario, "--check", "--out", out_dir, "--no-record"])
said = r.stdout
check("a valid scenario: exit 0", r.returncode == 0, (r.returncode, r.stderr))
check("says it is valid", "scenario 'checked'" in said and "valid" in said.splitlines()[0], said[:200])
for bid, kind, phases in boats:
    line = next((l for l in said.splitlines() if l.strip().startswith(bid + ":")), "")
    check(f"{bid}: its kind and mission", kind in line and f"mission 'm-{bid}'" in line, line)
    check(f"{bid}: every phase, in order", f"({', '.join(phases)})" in line, line)
check("the obstacle", "buoy: radius 3 m, still at (0, 40)" in said, said)
check("the checks, by name", "no collision" in said and f"b0 reaches phase '{boats[0][2][-1]}'" in said, said)
expected = ["ais"] + [f"boat-{b[0]}" for b in boats] + ["shore", "physics"]
check("the processes (no recorder with --no-record, a broadcaster for the obstacle)",
      f"processes  {len(expected)}: {' '.join(expected)}" in said, said)
check("no run folder made", not os.path.exists(out_dir), out_dir)

r = run([scenario, "--check", "--out", out_dir])
check("with the recorder: it comes first", f"processes  {len(expected) + 1}: record ais" in r.stdout, r.stdout)

# A broken mission inside: refused with its path, nothing made.
with open(scenario, "a") as f:
    f.write("  - phase_reached: {boat: nobody, phase: x}\n")
r = run([scenario, "--check", "--out", out_dir])
check("a broken scenario: exit 2", r.returncode == 2, (r.returncode, r.stdout))
check("names the mistake", "unknown boat 'nobody'" in r.stderr, r.stderr)
check("prints no summary", "processes" not in r.stdout, r.stdout)
check("still no run folder", not os.path.exists(out_dir), out_dir)

for f in failures:
    print("FAIL " + f)
sys.exit(1 if failures else 0)
