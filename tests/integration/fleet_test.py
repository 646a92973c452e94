#!/usr/bin/env python3
"""Integration tests of the fleet: real processes (physics, boats, shore, ais, launch) talking
over DDS (the build's backend) on loopback, each test on a DDS domain of its own.

Usage: fleet_test.py BIN_DIR SOURCE_DIR WORK_DIR TEST [OTHER_BIN_DIR]
Tests: avoid, push_and_reject, late_boat, deterministic, contact_range, bad_profile, loopback_only,
       ais_feeds, ais_simulated, start_timeout, view_refused, ais_refused, in_process, discovery_server, lan_netns_discovery_server (Fast DDS
       builds), mixed_vendors, lan_netns (need OTHER_BIN_DIR: the services of a build on the other DDS
       backend)
Exit 0 pass, 1 fail, 77 skipped (ctest SKIP_RETURN_CODE).
"""
import contextlib
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time

BIN, SRC, WORK, TEST = sys.argv[1:5]
OTHER_BIN = sys.argv[5] if len(sys.argv) > 5 else None
SCENARIOS = os.path.join(SRC, "tests/integration/scenarios")
MISSIONS = os.path.join(SRC, "tests/integration/missions")
# A domain per test. Both builds use the same ids, one build after the other: a second suite run at
# the same time on this host is refused by vfleet-launch (domain in use) rather than mixed in.
DOMAIN = {"avoid": 140, "push_and_reject": 141, "late_boat": 142, "deterministic": 143, "in_process": 144,
          "bad_profile": 145, "loopback_only": 146, "ais_feeds": 147, "mixed_vendors": 148,
          "lan_netns": 149, "ais_simulated": 159,
          "start_timeout": 164, "discovery_server": 169, "lan_netns_discovery_server": 171,
          "view_refused": 179, "contact_range": 180, "ais_refused": 185}[TEST]
failures = []


def check(condition, what):
    print(("PASS " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


def launch(scenario, out, domain, extra=(), timeout=300):
    shutil.rmtree(out, ignore_errors=True)
    run = subprocess.run([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, scenario), "--out", out,
                          "--domain", str(domain), *extra], capture_output=True, text=True, timeout=timeout)
    print(run.stdout[-3000:], run.stderr[-2000:], sep="\n")
    summary = json.load(open(os.path.join(out, "summary.json")))
    return run.returncode, summary


def shore(*args, timeout=60):
    return subprocess.run([os.path.join(BIN, "vfleet-shore"), *args, "--domain", str(DOMAIN)],
                          capture_output=True, text=True, timeout=timeout)


def status_row(boat):
    """The boat's row of `vfleet-shore status`, as a list of columns (None if absent)."""
    out = shore("status", "--listen", "10", "--wait-for", boat).stdout
    for line in out.splitlines()[1:]:
        cols = line.split()
        if cols and cols[0] == boat:
            return line, cols
    return None, None


def wait_for(predicate, seconds, what):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
    check(False, f"{what} within {seconds} s")
    return None


def status_time(boat):
    """The simulated time (s) of the boat's last status, from 'vfleet-shore status'."""
    line, _ = status_row(boat)
    if line is None or "t=" not in line:
        return None
    return float(line.split("t=", 1)[1].split()[0])


def test_avoid():
    out = os.path.join(WORK, "avoid")
    code, summary = launch("avoid.yaml", out, DOMAIN)
    check(code == 0, "launch exits 0 when every check passes")
    check(summary["passed"], "summary says passed")
    for c in summary["checks"]:
        check(c["passed"], f"check '{c['name']}': {c['detail']}")
    names = [c["name"] for c in summary["checks"]]
    check("no collision" in names, "the no-collision check ran")
    events = [json.loads(l) for l in open(os.path.join(out, "events.jsonl"))]
    check(not any(e["kind"] == "collision" for e in events), "no collision event recorded")
    header = open(os.path.join(out, "states.csv")).readline().strip().split(",")
    check(header[:6] == ["t_s", "vehicle", "x_m", "y_m", "heading_deg", "speed_mps"], "states.csv header")
    vehicles = {l.split(",")[1] for l in list(open(os.path.join(out, "states.csv")))[1:]}
    check(vehicles == {"m1", "m2", "s1"}, f"states of all three boats recorded: {sorted(vehicles)}")
    contacts = {l.split(",")[1] for l in list(open(os.path.join(out, "contacts.csv")))[1:]}
    check({"zodiac", "tender"} <= contacts, "both obstacles broadcast as contacts")
    check(os.path.getsize(os.path.join(out, "tracks.png")) > 10000, "track plot written")


def test_push_and_reject():
    out = os.path.join(WORK, "push")
    shutil.rmtree(out, ignore_errors=True)
    run = subprocess.Popen([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, "long-patrol.yaml"), "--out",
                            out, "--domain", str(DOMAIN), "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True)
    try:
        row = wait_for(lambda: (status_row("m1")[1] or [None] * 5)[4] == "1" and status_row("m1"), 60,
                       "m1 acknowledges its first mission (revision 1)")
        # A second fleet told to run on this one's domain is refused before it starts anything.
        second_out = os.path.join(WORK, "push-second")
        shutil.rmtree(second_out, ignore_errors=True)
        second = subprocess.run([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, "avoid.yaml"), "--out",
                                 second_out, "--domain", str(DOMAIN)], capture_output=True, text=True, timeout=60)
        check(second.returncode == 2 and f"DDS domain {DOMAIN} is in use by another vfleet-launch" in second.stdout
              and not os.path.exists(second_out),
              f"a second launch on the running fleet's domain is refused (exit {second.returncode}: {second.stdout.strip()})")
        # A mission the boat's own checks refuse: it must say why and keep revision 1.
        r = shore("push", "--id", "m1", "--unchecked", os.path.join(MISSIONS, "m1-broken.yaml"), "--ack-timeout", "20")
        print(r.stdout, r.stderr)
        check(r.returncode == 3, f"push of a malformed mission exits 3 (refused), got {r.returncode}")
        check("REJECTED revision 2" in r.stdout and "unknown phase 'nowhere'" in r.stdout,
              "the refusal names the revision and the reason")
        line, cols = status_row("m1")
        print(line)
        check(cols is not None and cols[4] == "1" and cols[3] == "m1-east-then-loiter",
              "m1 keeps running revision 1 of its previous mission")
        check(line is not None and "unknown phase 'nowhere'" in line, "status shows the last rejection and why")
        # A good mission pushed mid-run is acknowledged and takes effect.
        r = shore("push", "--id", "m1", os.path.join(MISSIONS, "m1-west.yaml"), "--ack-timeout", "20")
        print(r.stdout, r.stderr)
        check(r.returncode == 0 and "acknowledged mission 'm1-west' revision 3" in r.stdout,
              "the mid-run push is acknowledged as revision 3")
        wait_for(lambda: (status_row("m1")[1] or [None] * 5)[2] == "westward", 30, "m1 enters the new mission's phase")
        # The heading check below looks at 20..30 s of simulated time after the switch: let that
        # much pass before m1 is sent home (a fast run gets through the commands in less).
        entered_at = status_time("m1")
        wait_for(lambda: entered_at is not None and (status_time("m1") or 0) >= entered_at + 31, 120,
                 "31 s of simulated time pass in the pushed mission")
        # Fleet commands: stop and resume one boat, send another home.
        for verb, boat, mode in (("stop", "m2", "stopped"), ("resume", "m2", "auto"), ("home", "m1", "home")):
            r = shore("command", verb, "--id", boat)
            check(r.returncode == 0 and f"{boat}: acknowledged command '{verb}'" in r.stdout,
                  f"'vfleet-shore command {verb} --id {boat}' is acknowledged ({r.stdout.strip()})")
            wait_for(lambda: (status_row(boat)[1] or [None] * 2)[1] == mode, 30, f"{boat} reports mode '{mode}'")
        r = shore("command", "stop", "--id", "m9", "--ack-timeout", "2")
        check(r.returncode == 1 and "m9: no acknowledgement of command 'stop'" in r.stdout,
              f"a command to a boat that is not there is not acknowledged (exit {r.returncode})")
        # To every boat: each new station hears the boats one by one as it discovers them, and
        # "all did" must mean both, not the first to answer (3 rounds, each a fresh process).
        for verb in ("stop", "resume", "stop"):
            r = shore("command", verb)
            check(r.returncode == 0 and all(f"{b}: acknowledged command '{verb}'" in r.stdout for b in ("m1", "m2")),
                  f"'vfleet-shore command {verb}' to every boat: both acknowledge ({r.stdout.strip()!r})")
        r = shore("command", "stop", "now")
        check(r.returncode == 2 and "takes no NAME" in r.stderr, f"a stray argument is refused (exit {r.returncode})")
        r = shore("command", "operator", "x" * 40)
        check(r.returncode == 2 and "longer than 31 characters" in r.stderr,
              f"an operator command name longer than the wire carries is refused (exit {r.returncode})")
    finally:
        run.send_signal(signal.SIGINT)
        try:
            run.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            run.kill()
            check(False, "launch stops within 30 s of Ctrl-C")
    events = [json.loads(l) for l in open(os.path.join(out, "events.jsonl"))]
    check(any(e["kind"] == "mission_rejected" and e["subject"] == "m1" for e in events), "a mission_rejected event")
    check(any(e["kind"] == "phase_change" and e["subject"] == "m1" and e["other"] == "westward" for e in events),
          "a phase_change event into the pushed mission")
    # 20 to 30 s after entering the pushed mission, m1 heads west (before it was sent home).
    entered = [e["t_s"] for e in events if e["kind"] == "phase_change" and e["subject"] == "m1" and e["other"] == "westward"]
    rows = [l.split(",") for l in list(open(os.path.join(out, "states.csv")))[1:] if l.split(",")[1] == "m1"]
    headings = [float(r[4]) for r in rows if entered and entered[0] + 20 <= float(r[0]) <= entered[0] + 30]
    check(bool(headings) and all(abs(abs(h) - 180) < 45 for h in headings),
          f"m1 heads west after the push: {headings[-1] if headings else float('nan'):.0f} deg")


def test_late_boat():
    code, summary = launch("late-boat.yaml", os.path.join(WORK, "late"), DOMAIN)
    for c in summary["checks"]:
        check(c["passed"], f"check '{c['name']}': {c['detail']}")
    check(summary["boats"]["m2"].get("mission_revision") == 1, "the late boat runs the mission pushed before it was up")
    check(code == 0, "launch exits 0")
    # In lock-step the same 4 s of wall time are more than the whole run: m2 would never start,
    # and the run must not pass as if it had.
    code, summary = launch("late-boat.yaml", os.path.join(WORK, "late-lockstep"), DOMAIN,
                           ("--clock", "lockstep", "--duration", "20", "--no-record", "--quiet"))
    problems = " ".join(summary.get("problems", []))
    check(code == 1 and not summary["passed"], f"a boat whose delay outlasts the run fails it (exit {code})")
    check("boat-m2 was never started: the run ended after" in problems and "before its start_delay_s of 4 s" in problems,
          f"and the summary says why: {problems[:300]}")


def test_start_timeout():
    # m2's "boat" exits at once, so it is never discovered: the launcher, physics and the shore
    # wait --start-timeout for it (30 s each by default), then the run goes on without it.
    out = os.path.join(WORK, "start-timeout")
    shutil.rmtree(out, ignore_errors=True)
    started = time.monotonic()
    run = subprocess.run([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, "two-boats-cross.yaml"),
                          "--out", out, "--domain", str(DOMAIN), "--quiet", "--no-record", "--duration", "5",
                          "--start-timeout", "4", "--bin", "boat-m2=/bin/false"],
                         capture_output=True, text=True, timeout=300)
    took = time.monotonic() - started
    print(run.stdout[-2000:], run.stderr[-1000:], sep="\n")
    check("not every boat and broadcaster was discovered within 4.0 s (--start-timeout)" in run.stdout,
          "the launcher waits --start-timeout for discovery, and says so")
    physics = open(os.path.join(out, "logs", "physics.log")).read()
    check("starting without: m2(not up)" in physics, "physics starts without the boat that never came up")
    check("t=5.0 s" in physics or "finished at t=5" in physics, "the run goes on with m1 to its end")
    check(run.returncode == 1 and "boat m2 never reported a status" in run.stdout,
          "the run fails, naming the boat that never joined it")
    check(took < 30, f"each wait ended after 4 s, not the default 30 (the whole run took {took:.1f} s)")


def test_view_refused():
    # The live view cannot serve (its port is taken) and exits at once: the launcher says so and
    # starts the run without waiting for it, as for any process that dies while the run starts.
    out = os.path.join(WORK, "view-refused")
    shutil.rmtree(out, ignore_errors=True)
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        started = time.monotonic()
        run = subprocess.run([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, "two-boats-cross.yaml"),
                              "--out", out, "--domain", str(DOMAIN), "--quiet", "--no-record", "--duration", "3",
                              "--view", f"127.0.0.1:{port}"], capture_output=True, text=True, timeout=300)
        took = time.monotonic() - started
    print(run.stdout[-2000:], run.stderr[-1000:], sep="\n")
    check(re.search(r"view died \(exit status 2 .*\), not restarted: it would refuse again", run.stdout) is not None,
          "the launcher reports the view's refusal, and does not restart it")
    check("the live view did not start" in run.stdout, "and says the live view did not start")
    check(run.returncode == 0 and "PASSED" in run.stdout, "the run itself goes on and passes")
    view_wait = 10  # what the launcher gives a view to start
    check(took < view_wait, f"the launcher did not wait for the dead view ({took:.1f} s in all, under {view_wait} s)")


def test_ais_refused():
    # The broadcaster cannot listen (its UDP port is taken) and exits 2: the run would have no
    # contacts, so the launcher stops it at once and says why, instead of running it without them.
    out = os.path.join(WORK, "ais-refused")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as taken:
        taken.bind(("127.0.0.1", 0))
        scenario = os.path.join(out, "udp-taken.yaml")
        with open(scenario, "w") as f:
            f.write("name: udp-taken\nclock: {mode: lockstep, period_s: 0.1, duration_s: 600}\n"
                    f"ais: {{udp_port: {taken.getsockname()[1]}}}\n"
                    "boats:\n  - {id: m1, start: {x: 0, y: 0}, mission: {name: east, phases: [{name: go, field: go_x}]}}\n")
        run = subprocess.run([os.path.join(BIN, "vfleet-launch"), scenario, "--out", os.path.join(out, "run"),
                              "--domain", str(DOMAIN), "--no-record"], capture_output=True, text=True, timeout=300)
    print(run.stdout[-2000:], run.stderr[-1000:], sep="\n")
    check(re.search(r"ais died \(exit status 2 .*\), not restarted: it would refuse again", run.stdout) is not None,
          "the launcher reports the broadcaster's refusal")
    check("[FAIL] ais refused its input or set-up (exit status 2), so the run was stopped" in run.stdout,
          "and that the run was stopped for it")
    check(run.returncode == 2 and "FAILED" in run.stdout, f"exit 2, as for invalid input (exit {run.returncode})")
    physics_log = os.path.join(out, "run", "logs", "physics.log")
    check(not os.path.exists(physics_log) or "steps in" not in open(physics_log).read(),
          "physics never stepped the run")
    summary = json.load(open(os.path.join(out, "run", "summary.json")))
    check(not summary["passed"] and any(f["process"] == "ais" and f.get("exit_code") == 2 for f in summary["faults"]),
          f"summary.json: failed, the broadcaster's exit in its faults ({summary['faults']})")


def test_deterministic():
    a = os.path.join(WORK, "det-a")
    b = os.path.join(WORK, "det-b")
    # Both fleets at once: the first on the domain its launcher picks, the second on the next id.
    # Had they met (the same boat ids, two physics), they would not agree: neighbouring domains
    # met through discovery before the profiles stopped participant ids at 119.
    def start(out, extra=()):
        shutil.rmtree(out, ignore_errors=True)
        return subprocess.Popen([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, "avoid.yaml"), "--out", out,
                                 "--duration", "120", "--quiet", *extra], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
    first = start(a)
    head = first.stdout.readline()
    found = re.search(r"DDS domain (\d+)", head)
    picked = int(found.group(1)) if found else None
    check(picked is not None and 20 <= picked <= 99, f"a launch without --domain picks one of 20..99 ({head.strip()})")
    second = start(b, ["--domain", str((picked or 20) + 1)])
    for run in (first, second):
        print(run.communicate(timeout=300)[0][-3000:])
    sa = open(os.path.join(a, "states.csv")).read()
    sb = open(os.path.join(b, "states.csv")).read()
    check(len(sa.splitlines()) > 3000, f"a long enough run to compare ({len(sa.splitlines())} rows)")
    check(sa == sb, "two lock-step runs side by side on neighbouring domains give identical states.csv")
    if sa != sb:
        for i, (x, y) in enumerate(zip(sa.splitlines(), sb.splitlines())):
            if x != y:
                print(f"first difference at row {i}:\n  {x}\n  {y}")
                break


def test_contact_range():
    """A contact range (ais.range_m): each boat gets a list of the reports within it, in its own
    partition, and steers exactly as it does hearing every contact: the same states.csv, byte for
    byte, as the same fleet without the range, while the recording shows what each list held."""
    ranged = os.path.join(SCENARIOS, "contact-range.yaml")
    # The same scenario without the range, next to the original so that its missions resolve alike.
    text = open(ranged).read()
    check("ais: {range_m: 300}" in text, "the scenario sets a contact range of 300 m")
    heard_all = os.path.join(WORK, "contact-range-all.yaml")
    os.makedirs(WORK, exist_ok=True)
    with open(heard_all, "w") as f:
        f.write(text.replace("ais: {range_m: 300}\n", "").replace("../../../deploy/", os.path.join(SRC, "deploy") + "/"))
    runs = {}
    for name, scenario in (("near", ranged), ("all", heard_all)):
        out = os.path.join(WORK, "contact-range-" + name)
        shutil.rmtree(out, ignore_errors=True)
        run = subprocess.run([os.path.join(BIN, "vfleet-launch"), scenario, "--out", out, "--domain", str(DOMAIN),
                              "--quiet"], capture_output=True, text=True, timeout=300)
        print(run.stdout[-2000:], run.stderr[-2000:], sep="\n")
        check(run.returncode == 0, f"the {name} run completes and passes its checks")
        runs[name] = out
    near, every = (open(os.path.join(runs[k], "states.csv")).read() for k in ("near", "all"))
    check(len(near.splitlines()) > 4000, f"a run long enough to compare ({len(near.splitlines())} rows)")
    check(near == every, "with the range the fleet's states.csv is byte-identical to the fleet hearing every contact")

    def export(out, topic):
        r = subprocess.run([os.path.join(BIN, "vfleet-record"), "export", os.path.join(out, "run.mcap"), "--topic", topic,
                            "--csv"], capture_output=True, text=True, timeout=120)
        import csv
        import io
        return list(csv.DictReader(io.StringIO(r.stdout))) if r.returncode == 0 else None

    own = export(runs["near"], "vf_boat_contacts")
    every_rows = export(runs["near"], "vf_contacts")
    check(own is not None and every_rows is not None, "the recording holds the boats' own lists and every contact's")
    own, every_rows = own or [], every_rows or []
    by_boat = {}
    for r in own:
        by_boat.setdefault(r["recipient"], []).append(r)
    check(sorted(by_boat) == ["m1", "m2", "s1"], f"each boat got lists of its own ({sorted(by_boat)})")
    check(not any(r["contact"].startswith("far") for r in own),
          "no boat's list ever held one of the anchored ring 1.5 km out")
    check(any(r["contact"].startswith("far") for r in every_rows), "while the list of every contact holds them")
    check(all(r["recipient"] == "" for r in every_rows), "the list of every contact names no recipient")
    steps = lambda rows, contact: {int(r["step"]) for r in rows if r["contact"] == contact}
    skiff = steps(by_boat.get("m1", []), "skiff")
    check(bool(skiff) and 0 not in skiff and max(skiff) > 1000,
          f"the skiff enters m1's list once within its range, not before (steps {min(skiff, default=None)}.."
          f"{max(skiff, default=None)})")
    per_step = len(own) / max(1, 3 * len({r["step"] for r in own}))
    full = len(every_rows) / max(1, len({r["step"] for r in every_rows}))
    check(per_step < full / 4, f"a boat's list holds {per_step:.1f} contacts a step, every contact's {full:.1f}")
    log = open(os.path.join(runs["near"], "logs", "boat-m1.log")).read()
    check("contacts within 300 m" in log, "the boat says that it hears the contacts within 300 m")


def test_in_process():
    """The service tests' in-process fleet (tests/support/in_process_fleet.hpp: every service's
    logic in one process on the in-process bus) against real processes over DDS: lock-step makes
    the runs the same, so the in-process bus keeps what the services rely on."""
    out = os.path.join(WORK, "in-process-dds")
    code, summary = launch("avoid.yaml", out, DOMAIN, ["--duration", "120"])
    check(summary["simulated_s"] >= 119, f"the fleet over DDS ran its 120 s ({summary['simulated_s']})")
    mine = os.path.join(WORK, "in-process")
    shutil.rmtree(mine, ignore_errors=True)
    os.makedirs(mine)
    runner = os.path.join(os.path.dirname(BIN.rstrip("/")), "tests", "vfleet-test-in-process")
    r = subprocess.run([runner, os.path.join(SCENARIOS, "avoid.yaml"), mine, "120"], capture_output=True, text=True,
                       timeout=300)
    print(r.stderr[-1000:])
    check(r.returncode == 0, f"the in-process run ends ({r.returncode})")
    dds_states = open(os.path.join(out, "states.csv")).read()
    mine_states = open(os.path.join(mine, "states.csv")).read()
    check(len(dds_states.splitlines()) > 3000 and mine_states == dds_states,
          f"states.csv is the same, byte for byte ({len(mine_states.splitlines())} and {len(dds_states.splitlines())} rows)")
    # The broadcaster's reports of the fleet's own boats depend on which FleetState it had heard
    # when it published (timing, over DDS); the obstacles' rows do not.
    def obstacle_rows(folder):
        return [l for l in open(os.path.join(folder, "contacts.csv")) if ",fleet," not in l]
    check(obstacle_rows(mine) == obstacle_rows(out), "the obstacles' rows of contacts.csv are the same")
    def phase_changes(folder):
        events = [json.loads(l) for l in open(os.path.join(folder, "events.jsonl"))]
        return sorted((e["t_s"], e["subject"], e["other"]) for e in events if e["kind"] == "phase_change")
    check(phase_changes(mine) == phase_changes(out) and phase_changes(out),
          f"the same phase changes at the same times: {phase_changes(out)}")


def test_bad_profile():
    boat = os.path.join(BIN, "vfleet-boat")
    r = subprocess.run([boat, "--id", "x", "--domain", str(DOMAIN), "--dds-profile", "/nonexistent/profile.xml"],
                       capture_output=True, text=True, timeout=30)
    check(r.returncode == 2 and "refusing to start" in r.stderr, f"a missing profile: exit 2 ({r.stderr.strip()})")
    broken = os.path.join(WORK, "broken.xml")
    os.makedirs(WORK, exist_ok=True)
    open(broken, "w").write("<dds><profiles><participant profile_name='x'")
    r = subprocess.run([boat, "--id", "x", "--domain", str(DOMAIN), "--dds-profile", broken], capture_output=True,
                       text=True, timeout=30)
    check(r.returncode == 2 and "refusing to start" in r.stderr, f"a broken profile: exit 2 ({r.stderr.strip()})")
    builtin = os.path.join(WORK, "builtin.xml")
    open(builtin, "w").write("""<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <participant profile_name="vfleet_loopback" is_default_profile="true"><rtps><name>defaults</name></rtps></participant>
</profiles></dds>""")
    r = subprocess.run([boat, "--id", "x", "--domain", str(DOMAIN), "--dds-profile", builtin], capture_output=True,
                       text=True, timeout=30)
    check(r.returncode == 2 and "refusing to start" in r.stderr,
          f"a profile with the vendor's default (multicast, all interfaces) transport: exit 2 ({r.stderr.strip()})")


def test_ais_feeds():
    out = os.path.join(WORK, "ais")
    shutil.rmtree(out, ignore_errors=True)
    run = subprocess.Popen([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, "ais-feeds.yaml"), "--out", out,
                            "--domain", str(DOMAIN), "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    # A class A report (MMSI 440348000) sent as a UDP datagram, as a receiver on the LAN would, but
    # to 127.0.0.1; repeated, since nothing says when the broadcaster has opened its port.
    line = b"!AIVDM,1,1,,A,16SteH0P00Jt63hHaa6SagvJ087r,0*42\r\n"
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    deadline = time.monotonic() + 60
    while run.poll() is None and time.monotonic() < deadline:
        sock.sendto(line, ("127.0.0.1", 29110))
        time.sleep(0.5)  # a feed's pace, not a synchronisation
    out_text = run.communicate(timeout=60)[0]
    print(out_text[-2000:])
    check(run.returncode == 0, "the run completes and its checks pass")
    rows = [l.strip().split(",") for l in list(open(os.path.join(out, "contacts.csv")))[1:]]
    ais = {r[1] for r in rows if r[2] == "ais"}
    check("371798000" in ais, "the logged NMEA file's vessel is broadcast as an AIS contact")
    check("440348000" in ais, "the vessel heard on the UDP port is broadcast as an AIS contact")
    first = next((r for r in rows if r[1] == "371798000"), None)
    check(first is not None and abs(float(first[3])) < 50 and abs(float(first[4])) < 50,
          f"its position is in the scenario's local frame, near the origin: {first[3:5] if first else None}")
    log = open(os.path.join(out, "logs", "ais.log")).read()
    check("1 messages decoded" in log, "the broadcaster reports what it decoded from the file")


def test_ais_simulated():
    out = os.path.join(WORK, "ais-simulated")
    shutil.rmtree(out, ignore_errors=True)
    scenario = os.path.join(SCENARIOS, "ais-simulated.yaml")
    feed = [os.path.join(BIN, "vfleet-ais"), "simulate", "--vessels", "150", "--seed", "5", "--radius-m", "300",
            "--scenario", scenario, "--duration", "8"]
    run = subprocess.Popen([os.path.join(BIN, "vfleet-launch"), scenario, "--out", out, "--domain", str(DOMAIN),
                            "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    ais_log = os.path.join(out, "logs", "ais.log")
    listening = lambda: os.path.exists(ais_log) and "listening for NMEA on udp 127.0.0.1:29114" in open(ais_log).read()
    deadline = time.monotonic() + 60
    while not listening() and run.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)  # polls the log for the line that says the port is open
    sent = None
    if listening():
        sent = subprocess.run(feed + ["--udp", "127.0.0.1:29114"], capture_output=True, text=True, timeout=60)
    feed_end = time.monotonic()
    out_text = run.communicate(timeout=120)[0]
    run_end = time.monotonic()
    print(out_text[-2000:])
    check(sent is not None and sent.returncode == 0 and "sentences sent" in sent.stderr,
          f"vfleet-ais simulate sent its traffic ({sent.stderr[-300:] if sent else 'not started'})")
    check(run.returncode == 0, "the run completes")
    check(run_end - feed_end >= 10, f"the run went on {run_end - feed_end:.1f} s after the feed stopped (>= 10)")
    # What the feed sent, printed again from the same seed: its class A vessels report every 2 or
    # 3 1/3 s, so each was heard during the 8 s.
    printed = subprocess.run(feed + ["--print", "--no-pace"], capture_output=True, text=True, timeout=60).stdout
    decoded = subprocess.run([os.path.join(BIN, "vfleet-ais"), "decode", "-q", "-"], input=printed,
                             capture_output=True, text=True, timeout=60).stdout
    class_a = {str(json.loads(l)["mmsi"]) for l in decoded.splitlines() if json.loads(l)["type"] == 1}
    rows = [l.strip().split(",") for l in list(open(os.path.join(out, "contacts.csv")))[1:]]
    heard = {r[1] for r in rows if r[2] == "ais"}
    check(len(class_a) > 80 and class_a <= heard,
          f"every class A vessel of the feed is broadcast as an AIS contact ({len(class_a & heard)} of {len(class_a)})")
    statuses = [r for r in csv_rows(os.path.join(out, "statuses.csv")) if r["vehicle"] == "m1"]
    ais_nearest = [float(r["t_s"]) for r in statuses if r["nearest_contact"] in heard]
    end_t = max(float(r["t_s"]) for r in statuses)
    check(bool(ais_nearest), "the boat had an AIS vessel as its nearest contact while the feed ran")
    late = [r for r in statuses if float(r["t_s"]) > end_t - 4]
    check(bool(late) and all(r["nearest_contact"] not in heard for r in late),
          f"once the feed stopped its vessels went stale: none is the boat's nearest in the last 4 s "
          f"(last AIS nearest at t={max(ais_nearest) if ais_nearest else None}, run end t={end_t})")


def csv_rows(path):
    import csv
    with open(path) as f:
        return list(csv.DictReader(f))


def default_interface():
    for line in open("/proc/net/route").read().splitlines()[1:]:
        cols = line.split()
        if cols[1] == "00000000":
            return cols[0]
    return None


def test_loopback_only():
    iface = default_interface()
    tcpdump = shutil.which("tcpdump")
    if not iface or not tcpdump or os.geteuid() != 0:
        print(f"SKIPPED: needs root, tcpdump and a default route (iface={iface}, tcpdump={tcpdump})")
        sys.exit(77)
    pcap = os.path.join(WORK, "external.pcap")
    os.makedirs(WORK, exist_ok=True)
    cap = subprocess.Popen([tcpdump, "-U", "-n", "-i", iface, "-w", pcap, "udp and not port 53"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    # tcpdump says "listening on IFACE" on stderr once it captures: the run starts after that.
    ready = cap.stderr.readline()
    check("listening on" in ready, f"tcpdump is capturing on {iface} ({ready.strip()})")
    try:
        code, summary = launch("avoid.yaml", os.path.join(WORK, "loopback"), DOMAIN, ["--duration", "60"])
        check(summary["simulated_s"] >= 59, "the fleet ran while the external interface was watched")
    finally:
        cap.send_signal(signal.SIGINT)
        err = cap.communicate(timeout=10)[1]
    print(err)
    counted = subprocess.run([tcpdump, "-n", "-r", pcap], capture_output=True, text=True).stdout.splitlines()
    check(len(counted) == 0, f"no UDP packet on {iface} during the run ({len(counted)} captured)")
    for line in counted[:10]:
        print("  " + line)


def process_vendor(log_path):
    """Which DDS vendor a service ran on, from the transport line it logs at start."""
    text = open(log_path).read()
    if "Fast DDS profile" in text:
        return "Fast DDS"
    if "Cyclone DDS configuration" in text:
        return "Cyclone DDS"
    return None


def test_mixed_vendors():
    """One fleet on both DDS vendors: physics, shore and boat m1 from the other backend's build;
    the launcher (its recorder), the AIS broadcaster and boats m2 and s1 from this one."""
    if not OTHER_BIN:
        print("SKIPPED: needs the bin folder of a build on the other DDS backend")
        sys.exit(77)
    out = os.path.join(WORK, "mixed")
    typo = subprocess.run([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, "avoid.yaml"), "--out", out,
                           "--domain", str(DOMAIN), "--bin", f"boat-m9={os.path.join(OTHER_BIN, 'vfleet-boat')}"],
                          capture_output=True, text=True, timeout=60)
    check(typo.returncode == 2 and "has no process of that name" in typo.stdout + typo.stderr,
          f"--bin for a process the scenario does not have is refused (exit {typo.returncode})")
    borrowed = {"physics": "vfleet-physics", "shore": "vfleet-shore", "boat-m1": "vfleet-boat"}
    extra = [arg for process, program in borrowed.items()
             for arg in ("--bin", f"{process}={os.path.join(OTHER_BIN, program)}")]
    code, summary = launch("avoid.yaml", out, DOMAIN, extra)
    check(code == 0, "launch exits 0 when every check passes")
    for c in summary["checks"]:
        check(c["passed"], f"check '{c['name']}': {c['detail']}")
    vendors = {p: process_vendor(os.path.join(out, "logs", p + ".log"))
               for p in ("physics", "boat-m1", "boat-m2", "boat-s1", "ais")}
    check(None not in vendors.values() and vendors["physics"] == vendors["boat-m1"] and
          vendors["boat-m2"] == vendors["boat-s1"] == vendors["ais"] and vendors["physics"] != vendors["boat-m2"],
          f"the fleet ran on both vendors: {vendors}")
    shore_log = open(os.path.join(out, "logs", "shore.log")).read()
    for boat in ("m1", "m2", "s1"):
        check(f"{boat}: acknowledged mission" in shore_log, f"{boat} acknowledged the shore's mission")
    events = [json.loads(l) for l in open(os.path.join(out, "events.jsonl"))]
    check(not any(e["kind"] == "collision" for e in events), "no collision event recorded")
    check({e["subject"] for e in events if e["kind"] == "phase_change"} >= {"m1", "m2", "s1"},
          "every boat changed phase (its events crossed to the recorder)")
    vehicles = {l.split(",")[1] for l in list(open(os.path.join(out, "states.csv")))[1:]}
    check(vehicles == {"m1", "m2", "s1"}, f"states of all three boats recorded: {sorted(vehicles)}")
    contacts = {l.split(",")[1] for l in list(open(os.path.join(out, "contacts.csv")))[1:]}
    check({"zodiac", "tender"} <= contacts, "both obstacles broadcast as contacts")
    # Lock-step makes the outcome independent of the middleware: the same run on this build alone
    # must give the same states, byte for byte.
    single = os.path.join(WORK, "mixed-single-vendor")
    single_code, _ = launch("avoid.yaml", single, DOMAIN + 50)
    check(single_code == 0, "the single-vendor run passes too")
    mixed_states = open(os.path.join(out, "states.csv")).read()
    single_states = open(os.path.join(single, "states.csv")).read()
    check(len(mixed_states.splitlines()) > 3000 and mixed_states == single_states,
          f"the mixed fleet's states.csv equals a single-vendor run's ({len(mixed_states.splitlines())} rows)")


def lan_profiles(folder, host, own, other, interface):
    """The deployed LAN profiles of both vendors, filled in for a host with address `own` on
    `interface` whose fleet also has a host at `other` (what a user edits by hand)."""
    fast = open(os.path.join(SRC, "deploy/dds/fastdds-lan.xml")).read()
    fast = fast.replace("192.168.1.10", "@OWN@").replace("192.168.1.11", other).replace("@OWN@", own)
    cyclone = open(os.path.join(SRC, "deploy/dds/cyclonedds-lan.xml")).read()
    cyclone = (cyclone.replace('name="eth0"', f'name="{interface}"').replace("192.168.1.10", own)
               .replace("192.168.1.11", other))
    paths = (os.path.join(folder, f"fastdds-lan-{host}.xml"), os.path.join(folder, f"cyclonedds-lan-{host}.xml"))
    for path, text in zip(paths, (fast, cyclone)):
        with open(path, "w") as f:
            f.write(text)
    return {"VFLEET_DDS_PROFILE": paths[0], "VFLEET_CYCLONEDDS_CONFIG": paths[1]}


@contextlib.contextmanager
def two_hosts():
    """A two-host LAN made of network namespaces: veth 10.231.0.1 (host A) <-> 10.231.0.2 (host B),
    nothing else, no route out. Yields {"a": (namespace, interface), "b": ...}; skips (exit 77)
    where namespaces cannot be made or entered; removed on the way out."""
    ip = shutil.which("ip")
    suffix = str(os.getpid())
    ns = {"a": "vfa" + suffix, "b": "vfb" + suffix}
    dev = {"a": "vfa" + suffix[-6:], "b": "vfb" + suffix[-6:]}
    if os.geteuid() != 0 or not ip or subprocess.run([ip, "netns", "add", ns["a"]]).returncode != 0:
        print(f"SKIPPED: needs root and 'ip netns' (euid={os.geteuid()}, ip={ip})")
        sys.exit(77)
    # Entering a namespace remounts / (--make-rslave): a chroot whose / is no mount point cannot.
    enter = subprocess.run([ip, "netns", "exec", ns["a"], "true"], capture_output=True, text=True)
    if enter.returncode != 0:
        subprocess.run([ip, "netns", "del", ns["a"]], capture_output=True)
        print(f"SKIPPED: cannot enter a network namespace here: {enter.stderr.strip()}")
        sys.exit(77)
    try:
        setup = [["netns", "add", ns["b"]], ["link", "add", dev["a"], "type", "veth", "peer", "name", dev["b"]]]
        for h, address in (("a", "10.231.0.1"), ("b", "10.231.0.2")):
            setup += [["link", "set", dev[h], "netns", ns[h]], ["-n", ns[h], "addr", "add", address + "/24", "dev", dev[h]],
                      ["-n", ns[h], "link", "set", dev[h], "up"], ["-n", ns[h], "link", "set", "lo", "up"]]
        for args in setup:
            r = subprocess.run([ip, *args], capture_output=True, text=True)
            check(r.returncode == 0, f"ip {' '.join(args)} {r.stderr.strip()}")
            if r.returncode != 0:
                raise RuntimeError("cannot set up the two hosts")
        yield {h: (ns[h], dev[h]) for h in "ab"}
    finally:
        for n in ns.values():
            subprocess.run([ip, "netns", "del", n], capture_output=True)


def on_host(folder, hosts, host, env, name, program):
    """A wrapper script that runs `program` on `host` with `env` (what --bin takes)."""
    wrapper = os.path.join(folder, name)
    with open(wrapper, "w") as f:
        f.write(f'#!/bin/sh\nexec {shutil.which("ip")} netns exec {hosts[host][0]} env '
                + " ".join(f"{k}={v}" for k, v in env.items()) + f' {program} "$@"\n')
    os.chmod(wrapper, 0o755)
    return wrapper


def launch_on_host_a(folder, hosts, env_a, extra):
    """vfleet-launch of avoid.yaml on host A, on the LAN profiles, in the clear; (exit code, run folder)."""
    out = os.path.join(folder, "run")
    argv = [shutil.which("ip"), "netns", "exec", hosts["a"][0], "env", *[f"{k}={v}" for k, v in env_a.items()],
            os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, "avoid.yaml"), "--out", out,
            "--domain", str(DOMAIN), "--lan", "--insecure", "--quiet", *extra]
    run = subprocess.run(argv, capture_output=True, text=True, timeout=300)
    print(run.stdout[-3000:], run.stderr[-2000:], sep="\n")
    return run.returncode, out


def lan_folder():
    folder = os.path.join(WORK, "lan-" + TEST)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    return folder


def test_lan_netns():
    """A fleet across a two-host LAN (two_hosts), both vendors on both hosts, on the deployed LAN
    profiles filled in as a user would. Host A: the launcher (recorder), physics, shore and boat
    s1; host B: boats m1 and m2 and the AIS broadcaster."""
    if not OTHER_BIN:
        print("SKIPPED: needs the bin folder of a build on the other DDS backend")
        sys.exit(77)
    folder = lan_folder()
    with two_hosts() as hosts:
        (_, dev_a), (_, dev_b) = hosts["a"], hosts["b"]
        env_a = lan_profiles(folder, "host-a", "10.231.0.1", "10.231.0.2", dev_a)
        env_b = lan_profiles(folder, "host-b", "10.231.0.2", "10.231.0.1", dev_b)
        bins = {"physics": os.path.join(OTHER_BIN, "vfleet-physics"), "shore": os.path.join(OTHER_BIN, "vfleet-shore"),
                "boat-m1": on_host(folder, hosts, "b", env_b, "m1-boat", os.path.join(OTHER_BIN, "vfleet-boat")),
                "boat-m2": on_host(folder, hosts, "b", env_b, "m2-boat", os.path.join(BIN, "vfleet-boat")),
                "ais": on_host(folder, hosts, "b", env_b, "ais", os.path.join(BIN, "vfleet-ais"))}
        # Plain on purpose (--insecure): a fleet of both vendors cannot be secure (README, Security).
        code, out = launch_on_host_a(folder, hosts, env_a, [a for p, b in bins.items() for a in ("--bin", f"{p}={b}")])
        check(code == 0, "launch across the two namespaces exits 0 (every check passes)")
        vendors = {p: process_vendor(os.path.join(out, "logs", p + ".log"))
                   for p in ("physics", "boat-m1", "boat-m2", "boat-s1", "ais")}
        check(len(set(vendors.values()) - {None}) == 2 and None not in vendors.values(),
              f"both vendors took part: {vendors}")
        logs = {p: open(os.path.join(out, "logs", p + ".log")).readline()
                for p in ("physics", "boat-m1", "boat-m2", "boat-s1", "ais")}
        check(all("LAN allowed" in line for line in logs.values()), "the processes ran on the LAN profiles (--lan)")
        # A process can only use the interface of the namespace it runs in.
        check("whitelists 10.231.0.1" in logs["physics"] and "whitelists 10.231.0.2" in logs["boat-m1"] and
              f"UDPv4 on {dev_b}" in logs["boat-m2"] and f"UDPv4 on {dev_b}" in logs["ais"] and
              f"UDPv4 on {dev_a}" in logs["boat-s1"], "each process ran on its host's own interface")
        events = [json.loads(l) for l in open(os.path.join(out, "events.jsonl"))]
        check({e["subject"] for e in events if e["kind"] == "phase_change"} >= {"m1", "m2", "s1"},
              "every boat's events crossed to the recorder on host A")


def test_lan_netns_discovery_server():
    """The same two-host LAN (two_hosts), every process on this Fast DDS build, discovering through
    the Fast DDS discovery server that vfleet-launch --discovery-server runs on host A. Host A:
    the launcher (recorder), the server, physics, shore and boat s1; host B: m1, m2 and the AIS
    broadcaster."""
    folder = lan_folder()
    with two_hosts() as hosts:
        env_a = lan_profiles(folder, "host-a", "10.231.0.1", "10.231.0.2", hosts["a"][1])
        env_b = lan_profiles(folder, "host-b", "10.231.0.2", "10.231.0.1", hosts["b"][1])
        bins = {p: on_host(folder, hosts, "b", env_b, p, os.path.join(BIN, program))
                for p, program in (("boat-m1", "vfleet-boat"), ("boat-m2", "vfleet-boat"), ("ais", "vfleet-ais"))}
        code, out = launch_on_host_a(folder, hosts, env_a, ["--discovery-server", "10.231.0.1:11811",
                                                            *[a for p, b in bins.items() for a in ("--bin", f"{p}={b}")]])
        check(code == 0, "launch across the two namespaces through the discovery server exits 0 (every check passes)")
        server = open(os.path.join(out, "logs", "discovery.log")).read()
        check("Server Addresses:   UDPv4:[10.231.0.1]:11811" in server and "UDPv4:[127.0.0.1]:11811" in server,
              "the discovery server ran on host A's LAN address (and its loopback, for host A's own clients)")
        for p in ("physics", "shore", "record", "boat-s1", "boat-m1", "boat-m2", "ais"):
            first = open(os.path.join(out, "logs", p + ".log")).readline()
            check("discovery via server UDPv4:[10.231.0.1]:11811 (CLIENT)" in first, f"{p} was a client of the server")
        events = [json.loads(l) for l in open(os.path.join(out, "events.jsonl"))]
        check({e["subject"] for e in events if e["kind"] == "phase_change"} >= {"m1", "m2", "s1"},
              "every boat's events crossed to the recorder on host A")


def test_discovery_server():
    """vfleet-launch --discovery-server on loopback: it runs Fast DDS's discovery server on
    127.0.0.1 and makes every process its client. The fleet passes with the same states as with
    simple discovery (lock-step). The control: with a "server" that never answers, nobody is
    discovered, so discovery did go through the server. A Cyclone build refuses the option."""
    server = "127.0.0.1:29115"
    out = os.path.join(WORK, "discovery-server")
    launch_help = subprocess.run([os.path.join(BIN, "vfleet-launch"), "--help"], capture_output=True, text=True).stdout
    if "Cyclone DDS XML configuration" in launch_help:  # --dds-profile's help names the build's vendor
        shutil.rmtree(out, ignore_errors=True)
        run = subprocess.run([os.path.join(BIN, "vfleet-launch"), os.path.join(SCENARIOS, "avoid.yaml"), "--out", out,
                              "--domain", str(DOMAIN), "--discovery-server", server], capture_output=True, text=True,
                             timeout=60)
        print(run.stdout, run.stderr)
        check(run.returncode == 2 and "--discovery-server needs a Fast DDS build" in run.stdout and
              "Cyclone DDS has no discovery server" in run.stdout, "a Cyclone build refuses a discovery server, saying why")
        return
    code, _ = launch("avoid.yaml", out, DOMAIN, ["--discovery-server", server, "--quiet"])
    check(code == 0, "the fleet passes with every process a client of the discovery server")
    for p in ("physics", "shore", "record", "boat-m1", "boat-m2", "boat-s1", "ais"):
        first = open(os.path.join(out, "logs", p + ".log")).readline()
        check("discovery via server UDPv4:[127.0.0.1]:29115 (CLIENT), no multicast [verified]" in first,
              f"{p} was a client of the server, on loopback only")
    profile = open(os.path.join(out, "logs", "discovery-server.xml")).read()
    check(re.findall(r"<address>([^<]*)</address>", profile) == ["127.0.0.1"] * 3,
          "the server itself was on 127.0.0.1 only (whitelist, listening and default locators)")
    plain = os.path.join(WORK, "discovery-simple")
    code, _ = launch("avoid.yaml", plain, DOMAIN, ["--quiet"])
    check(code == 0 and open(os.path.join(out, "states.csv")).read() == open(os.path.join(plain, "states.csv")).read(),
          "the run's states.csv equals the same run's with simple discovery")
    silent = os.path.join(WORK, "silent-server")
    with open(silent, "w") as f:
        f.write("#!/bin/sh\nexec sleep 600\n")
    os.chmod(silent, 0o755)
    control = os.path.join(WORK, "discovery-control")
    code, _ = launch("two-boats-cross.yaml", control, DOMAIN,
                     ["--discovery-server", server, "--bin", f"discovery={silent}", "--quiet", "--no-record",
                      "--duration", "3", "--start-timeout", "4"])
    physics = open(os.path.join(control, "logs", "physics.log")).read()
    check(code != 0 and "starting without: m1(not up) m2(not up)" in physics,
          "with a server that never answers no boat is discovered (the clients use no other discovery)")


globals()["test_" + TEST]()
print(f"{TEST}: {'FAILED' if failures else 'passed'}")
sys.exit(1 if failures else 0)
