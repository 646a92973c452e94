#!/usr/bin/env python3
"""Recordings of real runs: vfleet-launch's run.mcap (vfleet-record, a real process on the run's
DDS domain), read by vfleet's own tools and by an independent MCAP implementation.

  lockstep  deploy/scenarios/fleet-demo.yaml (lock-step) records run.mcap. The TypeScript MCAP
            reader (@mcap/core, tests/js/mcap_check.mjs) finds every record valid, every CRC
            right, the index complete, every message decoding against its omgidl schema, and the
            decoded vehicle states equal to states.csv. `vfleet-record info` lists every topic
            with the counts the run implies; `export --topic vf_fleet_state --csv` gives
            states.csv's rows. `vfleet-boat --replay` of each boat reports identical commands; a
            controller parameter set to its default value changes nothing; a changed one is
            reported at a step, with the field and both values.
  killed    a vfleet-record killed with SIGKILL mid-run: `vfleet-record info` reads every chunk
            it had closed, says where the file ends, and exits 0; export and replay use what it
            holds.
  republish vfleet-replay --lockstep publishes a recording again on a domain of its own while a
            second vfleet-record records that domain: the second recording holds every message of
            the first's topics, in the same order (each boat's commands in order), with the same
            content. (Not a boat replay from it: each topic has its own writer there, so the
            topics interleave otherwise than in the live run, which a replayed controller needs.)
  bad_input recordings that are not MCAP, are empty, or have a flipped byte in a chunk: info,
            export and replay each refuse with exit 2 and a message naming the problem (and the
            byte offset), never crash.

Usage: record_test.py BIN_DIR SOURCE_DIR WORK_DIR CASE
"""
import csv
import fcntl
import os
import re
import shutil
import signal
import subprocess
import sys
import time

BIN, SRC, WORK, CASE = sys.argv[1:5]
DEMO = os.path.join(SRC, "deploy/scenarios/fleet-demo.yaml")
CHECKER = os.path.join(SRC, "tests/js/mcap_check.mjs")
failures = []


def check(condition, what):
    print(("PASS " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


def run(args, timeout=300):
    p = subprocess.run([os.path.join(BIN, args[0]), *args[1:]], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def info_counts(text):
    """{topic: count} from `vfleet-record info`."""
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^\s+\(\d+\) (\S+)\s+(\d+) msgs", text, re.M)}


def demo_run(name, *extra):
    out = os.path.join(WORK, name)
    shutil.rmtree(out, ignore_errors=True)
    code, stdout, stderr = run(["vfleet-launch", DEMO, "--out", out, "--quiet", *extra], timeout=600)
    check(code == 0, f"vfleet-launch fleet-demo {' '.join(extra)} passes (exit {code})")
    if code != 0:
        print(stdout[-3000:], stderr[-3000:])
    return out


def states_rows(out):
    with open(os.path.join(out, "states.csv")) as f:
        return list(csv.DictReader(f))


def test_lockstep():
    if not os.path.isdir(os.path.join(SRC, "tests/js/node_modules/@mcap/core")):
        check(False, "tests/js/node_modules holds the MCAP reader (deploy/setup.sh installs it)")
        return
    out = demo_run("lockstep")
    mcap = os.path.join(out, "run.mcap")
    check(os.path.isfile(mcap), "the run folder holds run.mcap")
    p = subprocess.run(["node", CHECKER, mcap, "--states", os.path.join(out, "states.csv")], capture_output=True,
                       text=True, timeout=300)
    print(p.stdout[-2000:], p.stderr[-2000:])
    check(p.returncode == 0 and "mcap_check: OK" in p.stdout,
          "the independent MCAP reader validates the file and its vehicle states equal states.csv")

    code, text, err = run(["vfleet-record", "info", mcap])
    counts = info_counts(text)
    print(text)
    rows = states_rows(out)
    steps = len({r["step"] for r in rows})
    boats = len({r["vehicle"] for r in rows})
    # Every topic but vf_vehicle_state, whose states vf_fleet_state carries (the launcher leaves it out).
    check(code == 0 and len(counts) == 13 and "vf_vehicle_state" not in counts,
          f"info lists the 13 topics the launcher records (exit {code}, {len(counts)} listed)")
    check(counts.get("vf_fleet_state") == steps, f"one fleet state per step: {counts.get('vf_fleet_state')} for {steps} steps")
    check(counts.get("vf_actuator_command") == steps * boats,
          f"one command per boat and step: {counts.get('vf_actuator_command')} for {steps} x {boats}")
    check(counts.get("vf_mission", 0) >= boats, f"every boat's mission recorded ({counts.get('vf_mission')})")
    check("summary:     present, CRCs valid" in text, "info finds the summary and its CRCs valid")

    csv_out = os.path.join(out, "fleet_state.csv")
    code, _, err = run(["vfleet-record", "export", mcap, "--topic", "vf_fleet_state", "--csv", "-o", csv_out])
    with open(csv_out) as f:
        exported = list(csv.DictReader(f))
    check(code == 0 and len(exported) == len(rows), f"export gives one row per state: {len(exported)} for {len(rows)}")
    same = all(e["step"] == r["step"] and e["vehicle"] == r["vehicle"] and
               abs(float(e["x_m"]) - float(r["x_m"])) < 1e-4 for e, r in zip(exported, rows))
    check(same, "exported states are states.csv's, row for row")

    for boat in sorted({r["vehicle"] for r in rows}):
        code, text, err = run(["vfleet-boat", "--replay", mcap, "--id", boat])
        check(code == 0 and "identical" in text, f"replay of {boat}: {text.strip()}")
    code, text, _ = run(["vfleet-boat", "--replay", mcap, "--id", "m1", "--controller", "heading_gain=2"])
    check(code == 0 and "identical" in text, f"replay of m1 with heading_gain at its default (2): {text.strip()}")
    code, text, _ = run(["vfleet-boat", "--replay", mcap, "--id", "m1", "--controller", "heading_gain=2.5"])
    m = re.search(r"differ from step (\d+) \(t=[\d.]+ s\): (\w+) recorded (\S+), replayed (\S+)", text)
    check(code == 1 and m is not None, f"replay of m1 with heading_gain 2.5 reports the first step that differs: {text.strip()}")
    if m:
        recorded, replayed = float(m.group(3).rstrip(",")), float(m.group(4))
        check(m.group(2) == "steering_rad" and recorded != replayed,
              f"the difference is in the steering, with both values ({recorded} vs {replayed})")
    code, text, err = run(["vfleet-boat", "--replay", mcap, "--id", "zz"])
    boats = ", ".join(sorted({r["vehicle"] for r in rows}))
    check(code == 2 and f"no state of boat 'zz' (its boats: {boats})" in err,
          f"replay of a boat the recording lacks is refused, naming the boats it holds: {err.strip()}")
    code, _, err = run(["vfleet-boat", "--replay", mcap, "--id", "m1", "--controller", "rudder_gain=3"])
    check(code == 2 and "no such motorboat controller parameter" in err, f"an unknown parameter is refused: {err.strip()}")
    code, text, err = run(["vfleet-boat", "--replay", mcap, "--id", "m1", "--contact-range", "100"])
    check(code == 2 and "holds no contact list of boat 'm1's own" in text + err,
          f"a contact range for a run that had none is refused, not replayed deaf (exit {code})")


def test_killed():
    os.makedirs(WORK, exist_ok=True)
    domain = "176"
    mcap = os.path.join(WORK, "killed.mcap")
    if os.path.exists(mcap):
        os.remove(mcap)
    recorder = subprocess.Popen([os.path.join(BIN, "vfleet-record"), "--domain", domain, "-o", mcap,
                                 "--progress-every", "0"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out = os.path.join(WORK, "killed-run")
    shutil.rmtree(out, ignore_errors=True)  # a run.mcap left from an older run must not pass for this one's
    launcher = subprocess.Popen([os.path.join(BIN, "vfleet-launch"), DEMO, "--out", out, "--domain", domain,
                                 "--no-record", "--progress-every", "0.2"], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
    # Killed once the run is under way and the file holds a few closed chunks (they close each
    # second of receive time).
    deadline = time.time() + 120
    while time.time() < deadline and (not os.path.exists(mcap) or os.path.getsize(mcap) < 400_000):
        if launcher.poll() is not None:
            break
        time.sleep(0.1)
    recorder.send_signal(signal.SIGKILL)
    recorder.wait(timeout=30)
    size = os.path.getsize(mcap)
    launcher.communicate(timeout=600)
    check(launcher.returncode == 0, f"the run itself is unaffected (exit {launcher.returncode})")
    check(not os.path.exists(os.path.join(out, "run.mcap")), "--no-record: the launcher recorded nothing itself")
    code, text, err = run(["vfleet-record", "info", mcap])
    print(text, err)
    counts = info_counts(text)
    m = re.search(r"messages:\s+(\d+)", text)
    check(code == 0 and m and int(m.group(1)) > 0, f"info reads the killed recording ({size} bytes): exit {code}")
    check(f"ends at byte {size}" in text and "complete chunks before it were read" in text,
          "info says where the file ends and that the chunks before it were read")
    check(counts.get("vf_fleet_state", 0) > 0, f"states were recovered: {counts.get('vf_fleet_state')}")
    code, csv_text, err = run(["vfleet-record", "export", mcap, "--topic", "vf_actuator_command", "--csv"])
    check(code == 0 and csv_text.count("\n") > 1 and "ends at byte" in err, "export yields the recovered commands and says the file is cut")
    code, text, err = run(["vfleet-boat", "--replay", mcap, "--id", "s1"])
    check(code == 0 and "identical" in text, f"replay of s1 from the cut recording: {text.strip()}")


def messages_of(mcap, topic):
    """The CSV export of one topic: its messages' content, in order."""
    code, text, err = run(["vfleet-record", "export", mcap, "--topic", topic, "--csv"])
    check(code == 0, f"export {os.path.basename(mcap)} {topic}")
    return text.splitlines()


def test_republish():
    os.makedirs(WORK, exist_ok=True)
    out = os.path.join(WORK, "republish-run")
    shutil.rmtree(out, ignore_errors=True)
    code, _, _ = run(["vfleet-launch", DEMO, "--out", out, "--duration", "60", "--quiet"])
    first = os.path.join(out, "run.mcap")
    check(os.path.isfile(first), "a 60 s run recorded")
    second = os.path.join(WORK, "re-recorded.mcap")
    domain = "177"
    # A domain a fleet of this host runs on (its launcher holds the domain's lock, as this test does
    # for a moment) is refused: the recording would mix into that run.
    with open(f"/tmp/vfleet-domain-{domain}.lock", "a") as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        code, _, err = run(["vfleet-replay", first, "--domain", domain])
        fcntl.flock(held, fcntl.LOCK_UN)
    check(code == 2 and f"DDS domain {domain} is in use" in err, f"a replay onto a running fleet's domain is refused "
                                                                 f"(exit {code}: {err.strip()[-160:]!r})")
    topics = "vf_fleet_state,vf_actuator_command,vf_contacts,vf_wind,vf_mission,vf_run_state"
    recorder = subprocess.Popen([os.path.join(BIN, "vfleet-record"), "--domain", domain, "-o", second, "--topics", topics,
                                 "--progress-every", "0"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    code, text, err = run(["vfleet-replay", first, "--domain", domain, "--lockstep", "--topics", topics,
                           "--wait-for-readers", "20", "--progress-every", "0"])
    print(err)
    check(code == 0 and "messages sent" in err, f"vfleet-replay --lockstep exits 0 (exit {code})")
    recorder.send_signal(signal.SIGTERM)
    recorder.communicate(timeout=60)
    for topic in topics.split(","):
        a, b = messages_of(first, topic), messages_of(second, topic)
        if topic == "vf_actuator_command":
            # One writer per boat (its partition): each boat's in order, the boats' interleaving free.
            by_boat = lambda rows: {v: [r for r in rows if r.split(",")[2] == v] for v in {r.split(",")[2] for r in rows[1:]}}
            check(by_boat(a) == by_boat(b) and len(a) > 1,
                  f"{topic}: the re-recording holds the same {len(a) - 1} rows, each boat's in order ({len(b) - 1})")
        else:
            check(a == b and len(a) > 1, f"{topic}: the re-recording holds the same {len(a) - 1} rows, in order ({len(b) - 1})")


def test_bad_input():
    os.makedirs(WORK, exist_ok=True)
    good = os.path.join(WORK, "good.mcap")
    shutil.rmtree(os.path.join(WORK, "good-run"), ignore_errors=True)
    # 20 s: too short for the demo's checks (exit 1), long enough for several chunks.
    code, _, _ = run(["vfleet-launch", DEMO, "--out", os.path.join(WORK, "good-run"), "--duration", "20", "--quiet"])
    check(code in (0, 1) and os.path.isfile(os.path.join(WORK, "good-run", "run.mcap")), "a short run to corrupt")
    shutil.copy(os.path.join(WORK, "good-run", "run.mcap"), good)
    data = bytearray(open(good, "rb").read())
    flipped = os.path.join(WORK, "flipped.mcap")
    at = len(data) // 2
    data[at] ^= 0xFF
    open(flipped, "wb").write(data)
    text_file = os.path.join(WORK, "text.mcap")
    open(text_file, "w").write("t_s,vehicle\n0,m1\n")
    empty = os.path.join(WORK, "empty.mcap")
    open(empty, "wb").close()
    cases = [(flipped, r"byte \d+ .*(CRC mismatch|zstd|malformed)"), (text_file, "not an MCAP file"),
             (empty, "not an MCAP file"), (os.path.join(WORK, "missing.mcap"), "cannot open")]
    for path, why in cases:
        name = os.path.basename(path)
        for args in (["vfleet-record", "info", path], ["vfleet-record", "export", path, "--topic", "vf_wind"],
                     ["vfleet-boat", "--replay", path, "--id", "m1"]):
            code, out, err = run(args)
            said = (out + err).strip().splitlines()
            check(code == 2 and re.search(why, out + err) is not None,
                  f"{args[0]} {args[1]} {name}: exit {code}, '{said[-1] if said else ''}'")


{"lockstep": test_lockstep, "killed": test_killed, "republish": test_republish, "bad_input": test_bad_input}[CASE]()
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all checks passed")
