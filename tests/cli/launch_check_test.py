#!/usr/bin/env python3
"""vfleet-launch SCENARIO --check: the scenario and its missions checked, what the run would be
printed (every boat with its kind and mission phases, the obstacles, the checks, the processes),
and the domain, security and discovery it would run with, exit 0; a broken scenario, a --bin of
no such process, a keystore that cannot secure the fleet (--security or $VFLEET_SECURITY) or a
discovery server that cannot run ($VFLEET_DISCOVERY_SERVER) is exit 2 with the reason; nothing is
started and no run folder is made either way.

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


# The variables the launcher reads in place of --security and --discovery-server: unset, unless
# a case sets them.
QUIET_ENV = {k: v for k, v in os.environ.items() if k not in ("VFLEET_SECURITY", "VFLEET_DISCOVERY_SERVER")}


def run(args, **env):
    return subprocess.run([launch, *args], capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL,
                          env={**QUIET_ENV, **env})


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
          "checks:", "  - no_collision: {}", f"  - phase_reached: {{boat: b0, phase: {boats[0][2][-1]}}}",
          f"  - phase_reached: {{boat: b1, phase: {boats[1][2][-1]}, before_s: 60}}",
          "  - min_separation: {min_m: 0.05}",
          "  - min_separation: {boat: b0, other: buoy, min_m: 12.5, name: clear of the buoy}",
          "  - inside_area: {boat: b0, polygon: [[-500, -500], [500, -500], [500, 500]], by_m: 2, to_s: 50}",
          "  - outside_area: {boat: b1, polygon: [[-5, -5], [5, -5], [5, 5], [-5, 5]], by_m: 1, at_end: true}",
          "  - radial_error: {boat: b2, centre: [0, 0], radius_m: 50, max_m: 2.5, from_s: 20, to_s: 70}"]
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
for terms in [f"b1 reaches phase '{boats[1][2][-1]}': b1 enters phase '{boats[1][2][-1]}' before t = 60 s",
              "separation >= 0.05 m: the boats at least 0.05 m (centre to centre) from each other and every contact",
              "clear of the buoy: b0 at least 12.5 m (centre to centre) from buoy",
              "b0 inside the area: b0 always inside a polygon of 3 vertices (or at most 2 m out), from t = 0 s to 50 s",
              "b1 outside the area at the end: b1 at the end of the window outside a polygon of 4 vertices by at least 1 m",
              "b2 within 2.5 m of the circle: b2 within 2.5 m of the circle of radius 50 m about (0, 0), "
              "from t = 20 s to 70 s"]:
    check(f"a check with its terms: {terms.split(':')[0]}", f"    {terms}\n" in said, said)
expected = ["ais"] + [f"boat-{b[0]}" for b in boats] + ["shore", "physics"]
check("the processes (no recorder with --no-record, a broadcaster for the obstacle)",
      f"processes  {len(expected)}: {' '.join(expected)}" in said, said)
check("no run folder made", not os.path.exists(out_dir), out_dir)

r = run([scenario, "--check", "--out", out_dir])
check("with the recorder: it comes first", f"processes  {len(expected) + 1}: record ais" in r.stdout, r.stdout)

check("no domain given: the first free one", "domain     the first free of 20..99 when it starts" in said, said)
transport = next((l for l in said.splitlines() if l.startswith("  transport  ")), "")
check("the transport, verified, on loopback", "127.0.0.1" in transport and "[verified]" in transport, transport)
check("no keystore: no security", "security   none" in said, said)
check("no discovery server: simple discovery", "discovery  simple" in said, said)
check("the start waits 30 s and 1 s a boat by default",
      f"start      every process discovered within {30 + len(boats)} s (--start-timeout)" in said, said)
r = run([scenario, "--check", "--out", out_dir, "--start-timeout", "5"])
check("--start-timeout 5: 5 s", "discovered within 5 s (--start-timeout)" in r.stdout, r.stdout)
r = run([scenario, "--check", "--out", out_dir, "--domain", "7"])
check("--domain 7: domain 7", "domain     7\n" in r.stdout, r.stdout)
check("no contact range: no range line", "  range " not in said, said)
ranged = os.path.join(tmp, "ranged.yaml")
with open(ranged, "w") as f:
    f.write("\n".join(lines) + "\nais: {range_m: 250.5}\n")
r = run([ranged, "--check", "--out", out_dir])
check("a contact range: shown", r.returncode == 0 and
      "range      each boat hears the contacts within 250.5 m of it, from lists of its own" in r.stdout, r.stdout)
check("no mission here watches a contact: none named", "mission watches" not in r.stdout, r.stdout)
# A mission that watches a contact (a condition) and another boat (a cpa): the contact is named,
# since the boat sees it only within the range; the boat is not (it comes from the fleet state).
watching = os.path.join(tmp, "watching.yaml")
with open(watching, "w") as f:
    f.write("\n".join([
        "name: watching", "clock: {mode: lockstep, period_s: 0.1, duration_s: 10}", "boats:",
        "  - {id: w0, kind: motorboat, start: {x: 0, y: 0}, mission: {name: watch, phases: [",
        "      {name: wait, field: go_x, transitions: [",
        "        {when: {contact_in_polygon: {contact: buoy, polygon: [[0, 0], [10, 0], [10, 10]]}}, goto: go},",
        "        {when: {cpa: {contact: w1, within_m: 10, before_s: 5}}, goto: go}]},",
        "      {name: go, field: go_x}]}}",
        "  - {id: w1, kind: motorboat, start: {x: 50, y: 0},",
        "     mission: {name: idle, phases: [{name: on, field: go_x}]}}",
        "obstacles:", "  - {id: buoy, radius_m: 3, start: [0, 40]}", "ais: {range_m: 800}"]) + "\n")
r = run([watching, "--check", "--out", out_dir])
check("a mission that watches a contact, with a range: named, the fleet's boats not",
      r.returncode == 0 and "w0's mission watches buoy: it sees it only within 800 m of itself" in r.stdout and
      "w1's mission" not in r.stdout, (r.returncode, r.stdout, r.stderr))

# The options' checks, as a run makes them: each refusal is exit 2 with the reason, no summary, no folder.
def refused(what, args, reason, **env):
    r = run([scenario, "--check", "--out", out_dir, *args], **env)
    check(f"{what}: exit 2, says why", r.returncode == 2 and reason in r.stderr, (r.returncode, r.stderr[-300:]))
    check(f"{what}: no summary, no run folder", "processes" not in r.stdout and not os.path.exists(out_dir), r.stdout)
    return r


refused("--bin of a process the run has not", ["--bin", "boat-zz=/bin/true"], "has no process of that name")
refused("--bin of no program", ["--bin", f"physics={os.path.join(tmp, 'no-such-program')}"],
        f"physics: no executable program at {os.path.join(tmp, 'no-such-program')} (--bin)")
refused("--bin-dir without the programs", ["--bin-dir", tmp], f"no executable program at {tmp}/vfleet-physics (--bin-dir)")
r = run([scenario, "--check", "--out", "/dev/null"])
check("--out of something that is no folder: exit 2, says so",
      r.returncode == 2 and "--out /dev/null is not a folder" in r.stderr, (r.returncode, r.stderr[-300:]))
no_log = os.path.join(tmp, "no-log.yaml")
with open(no_log, "w") as f:
    f.write("\n".join(lines) + "\nais: {files: [no-such-log.nmea, " + tmp + "]}\n")
r = run([no_log, "--check", "--out", out_dir])
check("an NMEA log that is not there, or a folder: exit 2, each named",
      r.returncode == 2 and f"ais.files[0]: {tmp}/no-such-log.nmea does not exist" in r.stderr and
      f"ais.files[1]: {tmp} is not a file" in r.stderr and "processes" not in r.stdout, (r.returncode, r.stderr[-400:]))
missing_keys = os.path.join(tmp, "no-keys")
r = refused("--security of a folder that is no keystore", ["--security", missing_keys],
            f"no keystore at {missing_keys}")
check("a missing keystore is said once, not once for each identity", r.stderr.count(missing_keys) <= 2, r.stderr)
refused("$VFLEET_SECURITY of a folder that is no keystore", [], f"no keystore at {missing_keys}",
        VFLEET_SECURITY=missing_keys)
refused("$VFLEET_DISCOVERY_SERVER that is no address", [], "--discovery-server", VFLEET_DISCOVERY_SERVER="nowhere")
# A LAN profile without --lan is refused, as every process of the run would refuse it.
src = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
said_lan = ""
for lan in ("fastdds-lan.xml", "cyclonedds-lan.xml"):
    r = run([scenario, "--check", "--out", out_dir, "--dds-profile", os.path.join(src, "deploy", "dds", lan)])
    check(f"--dds-profile {lan} without --lan: exit 2 with the reason",
          r.returncode == 2 and r.stderr.strip() and "processes" not in r.stdout, (r.returncode, r.stderr[-300:]))
    said_lan += r.stderr
check("this build's own LAN profile: refused as not loopback-only", "is not loopback-only" in said_lan, said_lan)
missing_profile = os.path.join(tmp, "no-such-profile.xml")
refused("--dds-profile of no file", ["--dds-profile", missing_profile], missing_profile)

keys = os.path.join(tmp, "keys")
made = subprocess.run([os.path.join(os.path.dirname(launch), "vfleet-keys"), "init", keys, "--scenario", scenario],
                      capture_output=True, text=True, timeout=120)
check("a keystore for the scenario is made", made.returncode == 0, made.stdout + made.stderr)
r = run([scenario, "--check", "--out", out_dir], VFLEET_SECURITY=keys)
check("$VFLEET_SECURITY of the scenario's keystore: checked, shown", r.returncode == 0 and
      f"security   DDS Security from {os.path.realpath(keys)}: every identity valid" in r.stdout, (r.stdout, r.stderr))
other = os.path.join(tmp, "keys-other")
made = subprocess.run([os.path.join(os.path.dirname(launch), "vfleet-keys"), "init", other, "--ids", "b0"],
                      capture_output=True, text=True, timeout=120)
refused("a keystore without every boat's identity", ["--security", other], "boat-b1")

# A discovery server exists on Fast DDS only; the build under test says which it is.
r = run([scenario, "--check", "--out", out_dir], VFLEET_DISCOVERY_SERVER="127.0.0.1:11811")
if "needs a Fast DDS build" in r.stderr:
    check("$VFLEET_DISCOVERY_SERVER on a Cyclone DDS build: exit 2, no summary",
          r.returncode == 2 and "processes" not in r.stdout, (r.returncode, r.stdout))
else:
    check("$VFLEET_DISCOVERY_SERVER: the server shown and started first", r.returncode == 0 and
          "discovery  Fast DDS discovery server on 127.0.0.1:11811" in r.stdout and
          f"processes  {len(expected) + 2}: discovery record" in r.stdout, (r.stdout, r.stderr))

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
