#!/usr/bin/env python3
"""Fault injection on real fleets: real processes over DDS (this build's backend) on loopback,
each case on a DDS domain of its own.

  kill KIND     deploy/scenarios/fleet-demo.yaml, in lock-step; the process of KIND (physics,
                ais, shore, boat) is killed with SIGKILL at a random moment of the run (several
                seeds; a random boat for `boat`). The launcher restarts it and the run goes on:
                exit 0, every check passing, the fault in summary.json, no state row of any
                boat missing or doubled, the restarted boat in the phase it was in. Lock-step
                makes more checkable: but for a sailboat's tack timer, nothing of the run depends
                on the fault, so states.csv equals the run without it, byte for byte.
  lost_shore    a shore station killed for good: each boat enters the failsafe its mission
                declares within the declared time (the boats' logs' wall clock).
  stale_contacts the broadcaster killed for good: the boats carry on their contacts, then halt.
  many_contacts 300 scripted obstacles (more than one contact list carries): every obstacle is
                broadcast, in pages, and every boat hears every page of every step (the
                order of the pages, nearest first, is the broadcaster's unit tests').
  sigterm       SIGTERM ends each service within a second, whatever its peers are doing (a
                boat dead, physics waiting for it).
  launcher_killed vfleet-launch itself killed with SIGKILL mid-run: every process it started
                ends (SIGTERM, from the kernel's parent-death signal), so that no orphan fleet
                goes on on its domain.
  pushed_mission a mission pushed mid-run with `vfleet-shore push` (which then exits), and the
                boat killed: the restarted boat takes the pushed mission up, in its phase, from
                the run's shore, which kept it once the boat had acknowledged it.
  boat_gone     a boat killed for good in a lock-step run (restart: never): physics' watchdog
                takes its hull over (motor stopped) and the run goes on at full speed to its
                end without waiting for it again: one step goes on without its answer, not
                every step after it.

Usage: fault_test.py BIN_DIR SOURCE_DIR WORK_DIR CASE [ARG]
Exit 0 pass, 1 fail.
"""
import csv
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time
from datetime import datetime

BIN, SRC, WORK, CASE = sys.argv[1:5]
ARG = sys.argv[5] if len(sys.argv) > 5 else None
DEMO = os.path.join(SRC, "deploy/scenarios/fleet-demo.yaml")
SCENARIOS = os.path.join(SRC, "tests/integration/scenarios")
DOMAIN = {"kill": {"physics": 160, "ais": 161, "shore": 162, "boat": 163}.get(ARG, 164), "lost_shore": 165,
          "stale_contacts": 166, "many_contacts": 167, "sigterm": 168, "boat_gone": 184, "launcher_killed": 186,
          "pushed_mission": 200}[CASE]
SEEDS = (11, 23)
failures = []


def check(condition, what):
    print(("PASS " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


def children(pid):
    """The processes the launcher started: pid -> command line."""
    out = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            if ppid == pid:
                with open(f"/proc/{entry}/cmdline") as f:
                    out[int(entry)] = f.read().split("\0")
        except (OSError, ValueError, IndexError):
            pass
    return out


def pid_of(launcher, process):
    """The pid of one of the run's processes: physics, ais, shore or boat-ID."""
    for pid, argv in children(launcher.pid).items():
        name = os.path.basename(argv[0])
        if process == "physics" and name == "vfleet-physics":
            return pid
        if process == "ais" and name == "vfleet-ais":
            return pid
        if process == "shore" and name == "vfleet-shore":
            return pid
        if process.startswith("boat-") and name == "vfleet-boat" and argv[argv.index("--id") + 1] == process[5:]:
            return pid
    return None


def start(scenario, out, extra=()):
    shutil.rmtree(out, ignore_errors=True)
    return subprocess.Popen([os.path.join(BIN, "vfleet-launch"), scenario, "--out", out, "--domain", str(DOMAIN),
                             *extra], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1)


def wait_for_line(launcher, pattern, lines, seconds=60):
    """Reads the launcher's output until a line matches (the line), or it ends."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        line = launcher.stdout.readline()
        if not line:
            return None
        lines.append(line)
        if re.search(pattern, line):
            return line
    return None


def finish(launcher, lines, seconds=300):
    rest = launcher.communicate(timeout=seconds)[0]
    lines.append(rest)
    return launcher.returncode, "".join(lines)


def states(out):
    with open(os.path.join(out, "states.csv")) as f:
        return list(csv.DictReader(f))


def events(out):
    return [json.loads(l) for l in open(os.path.join(out, "events.jsonl"))]


def boat_waits_ran_out(out):
    """Steps a boat answered without all its inputs, its own wait (--step-wait-ms) having run out."""
    logs = os.path.join(out, "logs")
    return sum(open(os.path.join(logs, f)).read().count("answered without every contact list")
               for f in os.listdir(logs) if f.startswith("boat-"))


def late_steps(out):
    """Lock-step waits that ran out (physics stepped without an answer or a list): a run with
    none is the one lock-step makes exact; with one, a process was slower than step_timeout_s."""
    return len(re.findall(r"timed out after|going on without", open(os.path.join(out, "logs", "physics.log")).read()))


def reference_run():
    """The run without a fault: what a faulty one must equal. Run again (once, saying so) if
    the machine was too busy for one of its steps."""
    for attempt in (1, 2):
        out = os.path.join(WORK, "fault-reference")
        launcher = start(DEMO, out, ["--quiet"])
        code, text = finish(launcher, [])
        if code != 0:
            print(text[-3000:])
        if late_steps(out) == 0 or attempt == 2:
            break
        print("RETRY: the run without a fault had a late step")
    check(code == 0 and late_steps(out) == 0, "the run without a fault passes, no step late")
    return open(os.path.join(out, "states.csv")).read()


def every_step_once(out):
    by_boat = {}
    for r in states(out):
        by_boat.setdefault(r["vehicle"], []).append(int(r["step"]))
    ok = True
    for boat, steps in by_boat.items():
        if steps != list(range(steps[0], steps[0] + len(steps))) or steps[0] != 0:
            ok = False
            print(f"  {boat}: {len(steps)} rows, steps {steps[0]}..{steps[-1]}, not one per step")
    return ok and len(by_boat) == 4


def test_kill():
    reference = reference_run()
    shutil.copytree(os.path.join(WORK, "fault-reference"), os.path.join(WORK, f"fault-reference-{ARG}"), dirs_exist_ok=True)
    for seed in SEEDS:
        rng = random.Random(f"{ARG}-{seed}")
        process = ARG if ARG != "boat" else "boat-" + rng.choice(["m1", "m2", "s1", "s2"])
        delay = rng.uniform(0.0, 0.3)
        out = os.path.join(WORK, f"fault-{process}-{seed}")
        launcher = start(DEMO, out, ["--progress-every", "0.2"])
        lines = []
        started = wait_for_line(launcher, r"started physics", lines)
        check(started is not None, f"[seed {seed}] the run starts")
        # The first progress line past t=0 (one each 0.2 s of wall time): the boats are at sea;
        # then a random moment within the next third of a second.
        wait_for_line(launcher, r"t=\s*[1-9]", lines)
        time.sleep(delay)  # the fault's moment, chosen at random: not a synchronisation
        pid = pid_of(launcher, process)
        killed = pid is not None
        if killed:
            os.kill(pid, signal.SIGKILL)
        code, text = finish(launcher, lines)
        print(text[-2500:])
        if not killed:
            check(code == 0, f"[seed {seed}] {process} had already ended: the run passes")
            continue
        summary = json.load(open(os.path.join(out, "summary.json")))
        check(code == 0 and summary["passed"], f"[seed {seed}] {process} killed: the launcher exits 0, "
                                               f"every check passing")
        for c in summary["checks"]:
            check(c["passed"], f"[seed {seed}] check '{c['name']}': {c['detail']}")
        faults = [f for f in summary["faults"] if f["process"] == process]
        check(len(faults) == 1 and faults[0].get("signal") == 9 and faults[0]["restarted_at_t_s"] is not None,
              f"[seed {seed}] summary.json lists the fault, restarted: {summary['faults']}")
        kinds = {(e["kind"], e["subject"]) for e in events(out)}
        check(("process_fault", process) in kinds and ("process_restarted", process) in kinds,
              f"[seed {seed}] events.jsonl has the death and the restart")
        check(every_step_once(out), f"[seed {seed}] every boat has one state row per step, none missing")
        mine = open(os.path.join(out, "states.csv")).read()
        late = late_steps(out) + boat_waits_ran_out(out)
        same = "equals" if mine == reference else "differs from"
        if process in ("boat-s1", "boat-s2"):
            # A sailboat's controller holds a tack for a while; the restarted one starts its timer
            # afresh, so its track may differ (not its mission: the checks above).
            print(f"  (states.csv {same} the run without the fault)")
        elif late:
            # The restart took longer than a step's timeout: physics (or a boat) went on without
            # the answer (or a contact list).
            print(f"  ({late} late step(s) while {process} restarted: states.csv {same} the run without the fault)")
        else:
            check(mine == reference, f"[seed {seed}] no step late, so states.csv equals the run without the fault, "
                                     "byte for byte")
        if process.startswith("boat-"):
            log = open(os.path.join(out, "logs", process + ".log")).read()
            resumed = re.search(r"accepted \(\d+ phases\), resuming phase '([^']+)'", log)
            check(resumed is not None, f"[seed {seed}] the restarted boat resumed a phase: "
                                       f"{resumed.group(0) if resumed else 'no'}")
            if resumed:
                t_fault = faults[0]["t_s"]
                boat = process[5:]
                before = [e["other"] for e in events(out)
                          if e["kind"] == "phase_change" and e["subject"] == boat and e["t_s"] <= t_fault]
                check(before and before[-1] == resumed.group(1),
                      f"[seed {seed}] ... the phase it was in when it died ({before[-1] if before else None})")


def log_time(line):
    """The wall clock of a service's log line ("HH:MM:SS.mmm [who] ...") in seconds of the day."""
    t = datetime.strptime(line.split()[0], "%H:%M:%S.%f")
    return t.hour * 3600 + t.minute * 60 + t.second + t.microsecond * 1e-6


def test_lost_shore():
    out = os.path.join(WORK, "lost-shore")
    launcher = start(os.path.join(SCENARIOS, "failsafe-lost-shore.yaml"), out, ["--restart-of", "shore=never"])
    lines = []
    check(wait_for_line(launcher, r"started physics", lines) is not None, "the run starts")
    acked = wait_for_line(launcher, r"t=\s*[1-9]", lines)  # a progress line: the missions are running
    pid = pid_of(launcher, "shore")
    check(pid is not None and acked is not None, "the shore station runs")
    if pid is None:
        return
    os.kill(pid, signal.SIGKILL)
    killed_at = datetime.now()
    killed = killed_at.hour * 3600 + killed_at.minute * 60 + killed_at.second + killed_at.microsecond * 1e-6
    code, text = finish(launcher, lines)
    print(text[-2000:])
    for boat, after, phase in (("m1", 2.0, "hold"), ("m2", 4.0, "home-point")):
        log = open(os.path.join(out, "logs", f"boat-{boat}.log")).read().splitlines()
        entered = [l for l in log if "failsafe lost_shore ENTERED" in l]
        check(bool(entered), f"{boat} enters its lost-shore failsafe")
        if entered:
            waited = log_time(entered[0]) - killed
            # after_s from the last heartbeat, which came at most a heartbeat period (1 s) before the
            # shore died, give or take its sender's scheduling on two loaded cores (0.25 s).
            check(after - 1.25 <= waited <= after + 0.5,
                  f"{boat}: {waited:.2f} s after the shore died (declared {after} s after the last heartbeat)")
        ev = [e for e in events(out) if e["kind"] == "phase_change" and e["subject"] == boat]
        check(any(e["other"] == phase for e in ev), f"{boat} switches to the failsafe's phase '{phase}'")
    check(any(e["kind"] == "failsafe_entered" and e["other"] == "lost_shore" for e in events(out)),
          "events.jsonl has the failsafes")


def test_stale_contacts():
    out = os.path.join(WORK, "stale-contacts")
    launcher = start(os.path.join(SCENARIOS, "failsafe-stale-contacts.yaml"), out, ["--restart-of", "ais=never"])
    lines = []
    check(wait_for_line(launcher, r"started physics", lines) is not None, "the run starts")
    wait_for_line(launcher, r"t=\s*[1-9]", lines)
    pid = pid_of(launcher, "ais")
    check(pid is not None, "the broadcaster runs")
    if pid is None:
        return
    os.kill(pid, signal.SIGKILL)
    code, text = finish(launcher, lines)
    print(text[-2000:])
    ev = events(out)
    fault = next((e for e in ev if e["kind"] == "process_fault" and e["subject"] == "ais"), None)
    entered = next((e for e in ev if e["kind"] == "failsafe_entered" and e["other"] == "stale_contacts"
                    and e["subject"] == "m1"), None)
    check(fault is not None and entered is not None, "m1 enters its stale-contacts failsafe after the broadcaster died")
    if fault and entered:
        # 1.5 s of the contacts' age (simulated time) after the last list the boats had, whose stamp
        # contacts.csv holds (the launcher notices the death itself up to a poll later, so the
        # fault's time is no bound from below).
        lists = [float(r["t_s"]) for r in csv.DictReader(open(os.path.join(out, "contacts.csv")))
                 if r["source"] == "scripted"]
        last = max(lists) if lists else fault["t_s"]
        check(1.5 - 1e-6 <= entered["t_s"] - last <= 3.0 and entered["t_s"] >= fault["t_s"] - 1.0,
              f"... {entered['t_s'] - last:.2f} s (simulated) after the last contact list, at t={last:.1f} s "
              f"(declared 1.5 s; the broadcaster's death noticed at t={fault['t_s']:.1f} s)")
    rows = [r for r in states(out) if r["vehicle"] == "m1"]
    if entered:
        later = [float(r["speed_mps"]) for r in rows if float(r["t_s"]) >= entered["t_s"] + 20]
        check(bool(later) and max(later) < 0.2, f"m1 halted: speed over ground {max(later) if later else None} m/s "
                                                "20 s on")


def test_many_contacts():
    # 300 obstacles in a ring around the two boats, written out here: more than one list carries.
    scenario = os.path.join(WORK, "many-contacts.yaml")
    os.makedirs(WORK, exist_ok=True)
    with open(os.path.join(SCENARIOS, "many-contacts-base.yaml")) as f:
        text = f.read()
    obstacles = []
    rng = random.Random(300)
    for i in range(300):
        x, y = rng.uniform(-400, 400), rng.uniform(-400, 400)
        if abs(x) < 40 and abs(y) < 40:
            x += 80
        obstacles.append(f"  - {{id: o{i}, radius_m: 1, start: [{x:.1f}, {y:.1f}], velocity: {{x_mps: 0.2, y_mps: 0}}}}")
    with open(scenario, "w") as f:
        f.write(text.replace("obstacles: []", "obstacles:\n" + "\n".join(obstacles)))
    out = os.path.join(WORK, "many-contacts")
    launcher = start(scenario, out, ["--quiet"])
    code, text = finish(launcher, [])
    print(text[-2000:])
    check(code == 0, "the run with 300 obstacles passes its checks")
    rows = list(csv.DictReader(open(os.path.join(out, "contacts.csv"))))
    at_50 = {r["contact"] for r in rows if r["step"] == "50" and r["source"] == "scripted"}
    check(len(at_50) == 300, f"every obstacle is broadcast at a step ({len(at_50)} of 300)")
    log = open(os.path.join(out, "logs", "ais.log")).read()
    check("exceed the wire bound" not in log, "the broadcaster never refuses a list")
    boat_log = open(os.path.join(out, "logs", "boat-m1.log")).read()
    check("answered without every contact list" not in boat_log, "m1 hears every page of every step")


def test_sigterm():
    """SIGTERM to each service, one after the other, while the fleet runs with a boat dead."""
    out = os.path.join(WORK, "sigterm")
    launcher = start(DEMO, out, ["--restart", "never"])
    lines = []
    check(wait_for_line(launcher, r"started physics", lines) is not None, "the run starts")
    time.sleep(1.0)  # let the run get going: a moment of it, not a synchronisation
    dead = pid_of(launcher, "boat-m1")
    if dead:
        os.kill(dead, signal.SIGKILL)  # physics now waits for m1 at every step
    time.sleep(0.5)
    for process in ("boat-m2", "ais", "shore", "boat-s1", "physics"):
        pid = pid_of(launcher, process)
        if pid is None:
            check(False, f"{process} still runs to be told to stop")
            continue
        t0 = time.monotonic()
        os.kill(pid, signal.SIGTERM)
        gone = False
        while time.monotonic() - t0 < 10:
            try:
                with open(f"/proc/{pid}/stat") as f:
                    gone = f.read().rsplit(")", 1)[1].split()[0] == "Z"
            except OSError:
                gone = True  # reaped already (between a check for it and the read, too)
            if gone:
                break
            time.sleep(0.01)  # polling a process's end: nothing to wait on from here
        took = time.monotonic() - t0
        check(gone and took <= 1.0, f"SIGTERM ends {process} in {took:.2f} s (bound 1 s)")
    launcher.send_signal(signal.SIGINT)
    finish(launcher, lines, 60)


def test_launcher_killed():
    out = os.path.join(WORK, "launcher-killed")
    launcher = start(DEMO, out, ["--duration", "3000", "--progress-every", "0.2"])
    lines = []
    check(wait_for_line(launcher, r"t=\s*[1-9]", lines) is not None, "the run is under way")
    started = children(launcher.pid)
    names = sorted(os.path.basename(argv[0]) for argv in started.values())
    check(len(started) >= 7, f"the launcher's processes run: {names}")
    launcher.kill()
    launcher.wait(timeout=30)
    # Each must end on its own now: polled, since they are no children of this script to wait for.
    deadline = time.monotonic() + 20
    alive = dict(started)
    while alive and time.monotonic() < deadline:
        alive = {pid: argv for pid, argv in alive.items() if os.path.exists(f"/proc/{pid}") and
                 open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0] != "Z"}
        time.sleep(0.05)  # polling other processes' end: nothing to wait on from here
    check(not alive, "every process of the killed launcher ended by itself: " +
          (", ".join(os.path.basename(a[0]) for a in alive.values()) or "none left"))
    for pid in alive:
        os.kill(pid, signal.SIGKILL)  # leave nothing behind for the next test
    stopped = [f for f in os.listdir(os.path.join(out, "logs")) if f.endswith(".log") and
               "stopped by signal" in open(os.path.join(out, "logs", f)).read()]
    check(len(stopped) >= 3, f"they stopped as on SIGTERM, each saying so in its log: {sorted(stopped)}")


def test_boat_gone():
    out = os.path.join(WORK, "boat-gone")
    # Long enough that most of the run comes after the fault: every step of it would wait out
    # step_timeout_s (3 s) if physics kept waiting for the dead boat.
    launcher = start(DEMO, out, ["--duration", "900", "--restart-of", "boat-m1=never", "--progress-every", "0.2"])
    lines = []
    check(wait_for_line(launcher, r"m1:loiter", lines) is not None, "m1 reaches its loiter")
    pid = pid_of(launcher, "boat-m1")
    check(pid is not None, "m1's process runs")
    if pid:
        os.kill(pid, signal.SIGKILL)
    try:
        code, text = finish(launcher, lines, 400)
    except subprocess.TimeoutExpired:
        launcher.kill()
        code, text = finish(launcher, lines, 60)
        check(False, "the run ends (it did not within 400 s: physics waits for the dead boat at every step)")
    print(text[-2500:])
    summary = json.load(open(os.path.join(out, "summary.json")))
    check(code == 0 and summary["passed"], "the run passes: a fault is not a failed check")
    faults = [f for f in summary["faults"] if f["process"] == "boat-m1"]
    check(len(faults) == 1 and faults[0].get("signal") == 9 and faults[0]["restarted_at_t_s"] is None,
          f"summary.json lists m1's death, not restarted: {summary['faults']}")
    gone = [e for e in events(out) if e["kind"] == "watchdog" and e["subject"] == "m1" and e["other"] == "unattended"]
    check(len(gone) == 1 and gone[0]["t_s"] >= faults[0]["t_s"] - 0.2 if faults else False,
          f"physics' watchdog took m1's hull over once, after the kill: {gone}")
    check(re.search(r"WATCHDOG m1 unattended", text) is not None, "the progress output says so")
    late = late_steps(out)
    check(late <= 1, f"at most one step went on without m1's answer, none waited for it after that: {late}")
    check(every_step_once(out), "every boat has one state row per step to the end of the run, m1 included")
    m1 = [r for r in states(out) if r["vehicle"] == "m1"]
    after = [float(r["speed_mps"]) for r in m1 if float(r["t_s"]) >= 890]
    check(m1 and float(m1[-1]["t_s"]) == 900 and after and max(after) < 0.2,
          f"m1's hull drifts with its motor stopped (speed over ground at the end {after[-1] if after else None} m/s; "
          "the current is 0.05 m/s)")


def wait_for_log(path, pattern, seconds, count=1):
    """Polls a log file until `pattern` occurs `count` times (its matches), or None."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        try:
            found = re.findall(pattern, open(path).read())
        except OSError:
            found = []
        if len(found) >= count:
            return found
        time.sleep(0.2)
    return None


def test_pushed_mission():
    out = os.path.join(WORK, "pushed-mission")
    launcher = start(os.path.join(SCENARIOS, "long-patrol.yaml"), out, ["--no-record"])
    lines = []
    try:
        check(wait_for_line(launcher, r"started physics", lines) is not None, "the run starts")
        check(wait_for_line(launcher, r"t=\s*[1-9]", lines) is not None, "the missions are running")
        push = subprocess.run([os.path.join(BIN, "vfleet-shore"), "push", "--id", "m1",
                               os.path.join(SRC, "tests/integration/missions/m1-west.yaml"), "--domain", str(DOMAIN),
                               "--ack-timeout", "20"], capture_output=True, text=True, timeout=60)
        check(push.returncode == 0 and "acknowledged mission 'm1-west' revision 2" in push.stdout,
              f"the push is acknowledged as revision 2, and its process exits ({push.returncode}: {push.stdout.strip()})")
        shore_log = os.path.join(out, "logs", "shore.log")
        check(wait_for_log(shore_log, r"m1 acknowledged mission 'm1-west' revision 2 from another shore: kept", 20),
              "the run's shore keeps the pushed mission")
        boat_log = os.path.join(out, "logs", "boat-m1.log")
        check(wait_for_log(boat_log, r"phase 'westward'", 20), "m1 enters the pushed mission's phase")
        pid = pid_of(launcher, "boat-m1")
        check(pid is not None, "m1's process runs")
        if pid is None:
            return
        os.kill(pid, signal.SIGKILL)
        resumed = wait_for_log(boat_log, r"mission 'm1-west' revision 2 accepted \(1 phases\), resuming phase 'westward'", 60)
        check(resumed is not None, "the restarted m1 takes the pushed mission up again, in its phase, not the "
                                   "scenario's revision 1")
        # The first process took the scenario's mission, then the pushed one; the restarted one
        # only the pushed one.
        accepted = wait_for_log(boat_log, r"mission '[^']*' revision \d+ accepted", 1, count=1) or []
        check(len(accepted) == 3 and all("'m1-west' revision 2" in a for a in accepted[1:]),
              f"and not the scenario's first mission on the way: {accepted}")
    finally:
        launcher.send_signal(signal.SIGINT)
        finish(launcher, lines, 120)


globals()["test_" + CASE]()
print(f"{CASE} {ARG or ''}: {'FAILED' if failures else 'passed'}")
sys.exit(1 if failures else 0)
