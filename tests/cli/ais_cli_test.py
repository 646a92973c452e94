#!/usr/bin/env python3
"""The vfleet-ais command line as a user meets it: --help, exit codes, decoding from a pipe and
from a file; and the agreement test's skip where gpsdecode is not installed.

Usage: ais_cli_test.py VFLEET_AIS AIS_GPSDECODE_COMPARE SAMPLE_DIR
"""
import os
import subprocess
import sys
import tempfile

binary, compare, sample_dir = sys.argv[1:4]
passed = failed = 0
TYPE1 = "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A"  # MMSI 371798000, class A position


def run(args, stdin="", env=None):
    return subprocess.run([binary] + args, input=stdin, capture_output=True, text=True, timeout=60, env=env)


def check(name, condition, detail=""):
    global passed, failed
    if condition:
        passed += 1
    else:
        failed += 1
        print(f"FAIL {name}: {detail}")


for args in (["--help"], ["decode", "--help"], ["contacts", "--help"], ["simulate", "--help"]):
    r = run(args)
    check(f"'{' '.join(args)}' exits 0 with a usage text", r.returncode == 0 and "Usage" in r.stdout, r.returncode)

bad_usage = {
    "no subcommand": [],
    "an unknown subcommand": ["frobnicate"],
    "an unknown option": ["decode", "--bogus"],
    "a missing input file": ["decode", "/nonexistent/vfleet.nmea"],
    "contacts without an origin": ["contacts", "-"],
    "an origin off the globe": ["contacts", "--origin", "95,0", "/dev/null"],
    "an origin that is not two numbers": ["contacts", "--origin", "52.0;4.5", "/dev/null"],
    "simulate to a host name": ["simulate", "--udp", "localhost:10110", "--duration", "1"],
    "simulate to a port out of range": ["simulate", "--udp", "127.0.0.1:70000", "--duration", "1"],
    "simulate --no-pace without --print": ["simulate", "--no-pace", "--duration", "1"],
    "simulate --no-pace without a duration": ["simulate", "--no-pace", "--print"],
    "simulate with a class B share above 1": ["simulate", "--class-b", "1.5", "--print"],
    "simulate with both --origin and --scenario": ["simulate", "--origin", "48,-4", "--scenario", "/dev/null", "--print"],
    "simulate with a centre that is not two numbers": ["simulate", "--centre", "10", "--print"],
}
for name, args in bad_usage.items():
    r = run(args)
    check(f"{name} is exit 2 ({' '.join(args)})", r.returncode == 2 and r.stderr.strip() != "", (r.returncode, r.stderr))

r = run(["decode", "-"], stdin=TYPE1 + "\njunk\n")
check("decode - reads a pipe, decodes the good line and goes on past the bad one",
      r.returncode == 0 and '"mmsi":371798000' in r.stdout and "line 2" in r.stderr, (r.returncode, r.stdout, r.stderr))

with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "one.nmea")
    with open(path, "w") as f:
        f.write(TYPE1 + "\n")
    r = run(["contacts", "--origin", "48.38,-123.39", path])
    check("contacts FILE gives the vessel in the local frame", r.returncode == 0 and '"mmsi":371798000' in r.stdout,
          (r.returncode, r.stdout, r.stderr))

# simulate: the same seed prints the same sentences, another seed others; every one decodes.
sim = ["simulate", "--vessels", "40", "--duration", "120", "--print", "--no-pace"]
a, b, c = run(sim + ["--seed", "4"]), run(sim + ["--seed", "4"]), run(sim + ["--seed", "5"])
check("simulate --print --no-pace exits 0 and prints sentences", a.returncode == 0 and a.stdout.startswith("!AIVDM,"),
      (a.returncode, a.stderr))
check("simulate: the same seed gives the same sentences", a.stdout == b.stdout and len(a.stdout) > 1000)
check("simulate: another seed gives other sentences", a.stdout != c.stdout)
r = run(["decode", "-q", "-"], stdin=a.stdout)
lines = a.stdout.count("\n")
check("simulate's sentences all decode", r.returncode == 0 and " 0 lines rejected" in r.stderr and
      f"{lines} lines" in r.stderr and "1: " in r.stderr and "18: " in r.stderr, (lines, r.stderr))
# 40 vessels for 120 s: class A every 2 or 3 1/3 s, class B every 30 s, statics every 6 min.
check("simulate sends at ITU rates (between 8 and 20 sentences a second for 40 vessels)",
      8 * 120 <= lines <= 20 * 120, lines)

# Without gpsdecode on the PATH the agreement test skips (77), saying why, rather than failing.
r = subprocess.run([compare, binary, sample_dir], capture_output=True, text=True, timeout=120,
                   env={**os.environ, "PATH": "/nonexistent"})
check("the gpsdecode agreement test skips without gpsdecode", r.returncode == 77 and r.stdout.startswith("SKIPPED: "),
      (r.returncode, r.stdout))

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
