#!/usr/bin/env python3
"""Every vfleet program refuses a number option that is not a finite number in range (nan, inf,
a negative duration) at once, naming the option and the value, before it joins any fleet: CLI11's
own range checks let "nan" through, and an unchecked option took "-1" and "inf" as something else
(and 1e300 seconds overflowed the nanosecond clocks). So is a boat id that no boat can have.

Usage: number_options_test.py BIN_DIR SCENARIO
"""
import os
import subprocess
import sys

bin_dir, scenario = sys.argv[1:3]
failures = []

# (program and arguments before the option, option, bad values)
CASES = [
    (["vfleet-launch", scenario], "--duration", ["nan", "inf", "-1", "0", "1e300", "4e7", "0x10", "1e-400", "5s"]),
    (["vfleet-launch", scenario], "--start-timeout", ["nan", "0.5", "1e9"]),
    (["vfleet-launch", scenario], "--progress-every", ["nan", "-inf"]),
    (["vfleet-physics", scenario], "--duration", ["nan", "-1", "1e300"]),
    (["vfleet-physics", scenario], "--start-timeout", ["nan", "-3"]),
    (["vfleet-record", "-o", "/nonexistent/x.mcap"], "--duration", ["nan", "-1", "1e300"]),
    (["vfleet-record", "-o", "/nonexistent/x.mcap"], "--progress-every", ["nan", "-1"]),
    (["vfleet-replay", "/nonexistent.mcap"], "--speed", ["nan", "inf", "0", "1e-300", "5000"]),
    (["vfleet-replay", "/nonexistent.mcap"], "--wait-for-readers", ["nan", "-1"]),
    (["vfleet-shore", "push", "/nonexistent.yaml", "--id", "m1"], "--ack-timeout", ["nan", "-1"]),
    (["vfleet-shore", "status"], "--listen", ["nan", "0", "1e300"]),
    (["vfleet-view", "/nonexistent.mcap"], "--rate", ["nan", "100"]),
    (["vfleet-view", "/nonexistent.mcap"], "--speed", ["nan", "-1", "1e-300"]),
    (["vfleet-keys", "init", "/nonexistent/keys", "--ids", "m1"], "--days", ["nan", "0"]),
    (["vfleet-ais", "simulate"], "--class-b", ["nan", "1.5"]),
    (["vfleet-ais", "simulate"], "--duration", ["nan", "inf"]),
    (["vfleet-ais", "simulate"], "--radius-m", ["nan", "0", "2e6"]),
    (["vfleet-ais", "simulate"], "--centre", ["nan,0", "2e6,0", "0,-1e7"]),
    (["vfleet-ais", "decode", "-"], "--fragment-timeout", ["nan", "0"]),
    (["vfleet-boat", "--id", "m1"], "--contact-range", ["nan", "inf", "-1", "2e6"]),
    # Boat ids: a key on the wire, so one that no boat can have is refused as well.
    (["vfleet-shore", "push", "/nonexistent.yaml"], "--id", ["abcdefghijkl", "bad id!", "physics", ""]),
    (["vfleet-shore", "command", "stop"], "--id", ["a b", ""]),
    (["vfleet-shore", "status"], "--wait-for", ["m1;"]),
]

for prefix, option, values in CASES:
    for value in values:
        args = [os.path.join(bin_dir, prefix[0]), *prefix[1:], option, value]
        run = subprocess.run(args, capture_output=True, text=True, timeout=30, stdin=subprocess.DEVNULL)
        said = run.stderr + run.stdout
        what = f"{prefix[0]} {option} {value}"
        if run.returncode != 2 or option not in said or f"'{value}'" not in said:
            failures.append(f"{what}: exit {run.returncode}, said: {said.strip()[:300]}")
        else:
            print(f"PASS {what}: {said.strip().splitlines()[0]}")

for f in failures:
    print("FAIL " + f)
print(f"{sum(len(v) for _, _, v in CASES) - len(failures)} refused as they should be, {len(failures)} not")
sys.exit(1 if failures else 0)
