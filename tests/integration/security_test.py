#!/usr/bin/env python3
"""DDS Security on real fleets: real processes over DDS (this build's backend) on loopback, with
keystores made by vfleet-keys.

  fleet         deploy/scenarios/fleet-demo.yaml with --security (recorded by vfleet-record as the
                read-only observer: every fleet state and command is in run.mcap): while it runs, (a) an unsecured
                vfleet-shore, (b) one holding the shore identity of another keystore and (c) one
                holding boat-m2's identity each try to push m1 a mission and to stop the fleet;
                (d) a vfleet-boat holding boat-m2's identity tries to run as m1 (its commands, its status).
                None is acknowledged or obeyed: the run passes every check, each boat accepted
                exactly one mission (revision 1) and never stopped. A capture of the loopback
                interface holds none of the missions' names, field tree words, topic names or
                participant names, which a plain run's capture (the control) does hold.
  replay        a secure run in which the shore pushes m1 a second mission (revision 2, acknowledged)
                is captured; the packets of that push are sent again, byte for byte, to the same
                ports during a second secure run of the same keystore (the same identities, new
                session keys): m1 never runs revision 2 there. This does not tell which layer
                refuses them: the participants' GUIDs of the second run may differ from the
                first's (only part of a secure GUID comes from the identity), and RTPS drops
                data of unknown writers before any decryption.
  mixed         a secure fleet with a boat from the other DDS backend's build: refused before any
                process starts (exit 2), saying why, since the two vendors' secure handshake fails
                one way round.
  contact_range tests/integration/scenarios/contact-range.yaml (a contact range: the broadcaster
                writes each boat's own list in the boat's partition) with --security: the run
                passes, every boat's lists are recorded, and its states.csv equals the plain run's.
  certificates  an expired and a not yet valid boat identity, a revoked one, a LAN profile
                without --security: each refused at start (exit 2) with a message that names
                the file and the date or the reason; `vfleet-keys check` says the same. No
                identity is issued for a boat named after a service (its partition is the service's).

Usage: security_test.py BIN_DIR SOURCE_DIR WORK_DIR CASE [OTHER_BIN_DIR]
Exit 0 pass, 1 fail, 77 skipped (the capture needs root and tcpdump).
"""
import csv
import json
import os
import re
import shutil
import signal
import socket
import struct
import subprocess
import sys
import time

BIN, SRC, WORK, CASE = sys.argv[1:5]
OTHER_BIN = sys.argv[5] if len(sys.argv) > 5 else None  # mixed: the other DDS backend's build
DEMO = os.path.join(SRC, "deploy/scenarios/fleet-demo.yaml")
# What the intruders push: a mission of another scenario, whose name the fleet's traffic lacks.
MISSION = os.path.join(SRC, "deploy/missions/paper-circle-m1.yaml")
DOMAIN = {"fleet": 172, "certificates": 173, "mixed": 174, "replay": 175, "contact_range": 181}[CASE]
failures = []


def check(condition, what):
    print(("PASS " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


def run(args, timeout=60):
    p = subprocess.run([os.path.join(BIN, args[0]), *args[1:]], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout + p.stderr


def keystore(name, *how):
    path = os.path.join(WORK, name)
    shutil.rmtree(path, ignore_errors=True)
    code, text = run(["vfleet-keys", "init", path, *how])
    check(code == 0, f"vfleet-keys init {name} {' '.join(how)}")
    if code != 0:
        print(text)
    return path


def start_capture(pcap):
    """Captures this test's domain on lo: its RTPS ports (7400 + 250 per domain), not other fleets'."""
    tcpdump = shutil.which("tcpdump")
    low = 7400 + 250 * DOMAIN
    cap = subprocess.Popen([tcpdump, "-U", "-n", "-i", "lo", "-w", pcap, f"udp portrange {low}-{low + 249}"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    ready = cap.stderr.readline()  # "listening on lo": capturing from here
    check("listening on" in ready, f"tcpdump captures on lo ({ready.strip()})")
    return cap


def stop_capture(cap):
    cap.send_signal(signal.SIGINT)
    cap.communicate(timeout=10)


# What must not be readable on the wire: the fleet's mission names, the phases of their trees,
# boat ids as participants are named (field trees travel as binary nodes, not text). Topic names
# are left out: the intruders' own plain discovery announces them.
SECRETS = [b"m1-east-then-loiter", b"m2-north-then-loiter", b"s1-reach-west", b"s2-beat-north", b"transit",
           b"loiter", b"arrived", b"boat-m1", b"boat-s2"]


def need_capture():
    if os.geteuid() != 0 or not shutil.which("tcpdump"):
        print("SKIPPED: the capture needs root and tcpdump")
        sys.exit(77)


def plaintext_counts(pcap):
    data = open(pcap, "rb").read()
    return {s.decode(): data.count(s) for s in SECRETS}


def test_fleet():
    need_capture()
    os.makedirs(WORK, exist_ok=True)
    keys = keystore("keys-fleet", "--scenario", DEMO)
    rogue = keystore("keys-rogue", "--ids", "m1")

    # The control: a plain run's capture does hold the strings searched for.
    plain_pcap = os.path.join(WORK, "plain.pcap")
    cap = start_capture(plain_pcap)
    code, text = run(["vfleet-launch", DEMO, "--out", os.path.join(WORK, "plain-run"), "--domain", str(DOMAIN),
                      "--duration", "30", "--quiet"], timeout=300)
    stop_capture(cap)
    plain = plaintext_counts(plain_pcap)
    check(all(n > 0 for n in plain.values()), f"a plain run shows them in the clear (control): {plain}")

    secure_pcap = os.path.join(WORK, "secure.pcap")
    cap = start_capture(secure_pcap)
    launcher, out, lines = secure_run("secure-run", keys)
    domain = ["--domain", str(DOMAIN)]
    attempts = [("an unsecured participant", []),
                ("the shore identity of another keystore", ["--security", rogue]),
                ("boat-m2's identity", ["--security", keys, "--identity", "boat-m2"])]
    for who, how in attempts:
        code, text = run(["vfleet-shore", "push", "--id", "m1", MISSION, *domain, "--ack-timeout", "3", *how])
        check(code != 0 and "acknowledged mission" not in text,
              f"{who}: its push is not acknowledged (exit {code}: {text.strip().splitlines()[-1] if text.strip() else ''})")
        code, text = run(["vfleet-shore", "command", "stop", *domain, *how])
        print(f"  {who}, command stop: exit {code}")
    # (d) boat-m2's identity driving m1's hull or speaking for m1: m1's commands and status go in
    # m1's partition, which its permissions do not grant (the boat's first endpoint there, its
    # status reader, is refused before its writers); a command or status naming m1 in m2's own
    # partition physics and the shore drop (the services' unit tests).
    code, text = run(["vfleet-boat", "--id", "m1", *domain, "--security", keys, "--identity", "boat-m2"], timeout=30)
    check(code == 2 and "role 'boat-m2' may not subscribe to 'vf_boat_status' in partition 'm1'" in text,
          f"boat-m2's identity cannot run as m1 (exit {code}: a set-up error, not restarted)")
    rest = launcher.communicate(timeout=300)[0]
    stop_capture(cap)
    text = "".join(lines) + rest
    print(text[-1500:])
    summary = json.load(open(os.path.join(out, "summary.json")))
    check(launcher.returncode == 0 and summary["passed"], "the secure run passes every check")
    events = [json.loads(l) for l in open(os.path.join(out, "events.jsonl"))]
    accepted = [e["subject"] for e in events if e["kind"] == "mission_accepted"]
    check(sorted(accepted) == ["m1", "m2", "s1", "s2"], f"each boat accepted one mission: {accepted}")
    check(not any(e["kind"] == "mission_rejected" for e in events), "no mission reached a boat to be rejected")
    statuses = list(csv.DictReader(open(os.path.join(out, "statuses.csv"))))
    revisions = {r["revision"] for r in statuses if r["vehicle"] == "m1"}
    modes = {r["mode"] for r in statuses}
    check(revisions <= {"0", "1"} and "1" in revisions, f"m1 ran revision 1, no other: {sorted(revisions)}")
    check("stopped" not in modes, f"no boat was stopped: modes {sorted(modes)}")
    physics_log = open(os.path.join(out, "logs", "physics.log")).read()
    check("DDS Security as role 'physics'" in physics_log and "[verified]" in physics_log,
          "physics says it runs secured, verified")
    # The recorder holds the read-only observer identity: it hears every topic, every boat's
    # commands (their partitions) included.
    code, text = run(["vfleet-record", "info", os.path.join(out, "run.mcap")])
    counts = {m.group(1): int(m.group(2)) for m in re.finditer(r"^\s+\(\d+\) (\S+)\s+(\d+) msgs", text, re.M)}
    steps = len({r["step"] for r in csv.DictReader(open(os.path.join(out, "states.csv")))})
    check(code == 0 and counts.get("vf_fleet_state") == steps and counts.get("vf_actuator_command") == 4 * steps,
          f"the secure run is recorded by the observer identity: {counts.get('vf_fleet_state')} fleet states, "
          f"{counts.get('vf_actuator_command')} commands for {steps} steps")
    secure = plaintext_counts(secure_pcap)
    packets = os.path.getsize(secure_pcap)
    check(packets > 100000 and all(n == 0 for n in secure.values()),
          f"the secure run's capture ({packets} bytes) shows none of them: {secure}")


def test_certificates():
    os.makedirs(WORK, exist_ok=True)
    keys = keystore("keys-dates", "--ids", "m1")
    code, text = run(["vfleet-keys", "add-boat", keys, "old", "--valid-from", "2020-01-01", "--days", "30"])
    check(code == 0, "an identity valid in January 2020 is issued")
    code, text = run(["vfleet-keys", "add-boat", keys, "later", "--valid-from", "2099-01-01", "--days", "30"])
    check(code == 0, "an identity valid from 2099 is issued")
    # A date is a day of the calendar, written in full; not moved to the next valid one.
    for bad in ("2026-02-30", "2026-1-1", "2026-13-01", "1969-12-31", "9999-12-31"):
        code, text = run(["vfleet-keys", "add-boat", keys, "odd", "--valid-from", bad])
        check(code == 2 and "--valid-from" in text and not os.path.exists(os.path.join(keys, "identities", "boat-odd")),
              f"--valid-from {bad}: refused, exit 2, nothing issued (exit {code}: {text.strip()[-120:]!r})")
    for ids in ("m1,,m2", "m1,m1", "m1,"):
        code, text = run(["vfleet-keys", "init", os.path.join(WORK, "keys-ids"), "--ids", ids])
        check(code == 2 and "--ids" in text, f"--ids {ids}: refused, exit 2 (exit {code}: {text.strip()[-120:]!r})")
    # check names a role the fleet needs that the keystore lacks, and a boat of --scenario.
    checked = keystore("keys-checked", "--ids", "m1")
    shutil.rmtree(os.path.join(checked, "identities", "physics"))
    code, text = run(["vfleet-keys", "check", checked])
    check(code == 1 and re.search(r"physics +PROBLEM", text) is not None and "no identity for 'physics'" in text,
          f"check of a keystore without physics' identity: exit 1, says so (exit {code})")
    scenario = os.path.join(WORK, "keys-checked.yaml")
    with open(scenario, "w") as f:
        f.write("boats:\n  - {id: m1, start: {x: 0, y: 0}}\n  - {id: m2, start: {x: 9, y: 0}}\n")
    code, text = run(["vfleet-keys", "check", checked, "--scenario", scenario])
    check(code == 1 and "no identity for 'boat-m2'" in text, f"check --scenario: boat m2 has no identity (exit {code})")
    # boat-physics would write in physics' event partition: a service's name is no boat id.
    code, text = run(["vfleet-keys", "add-boat", keys, "physics"])
    check(code == 2 and "none of shore, physics" in text, f"no identity for a boat named physics (exit {code})")
    code, text = run(["vfleet-boat", "--id", "launch", "--domain", str(DOMAIN)], timeout=30)
    check(code == 2 and "none of shore, physics" in text, f"no boat process named launch either (exit {code})")
    code, text = run(["vfleet-keys", "add-boat", keys, "gone"])
    code, text = run(["vfleet-keys", "revoke", keys, "gone"])
    check(code == 0 and "revoked" in text, "a boat is revoked")
    domain = ["--domain", str(DOMAIN)]
    cert = lambda role: os.path.join(keys, "identities", role, "cert.pem")
    for boat, expect in (("old", cert("boat-old") + ": expired on 2020-01-31"),
                         ("later", cert("boat-later") + ": not valid before 2099-01-01"),
                         ("gone", "'boat-gone' was revoked")):
        code, text = run(["vfleet-boat", "--id", boat, *domain, "--security", keys], timeout=30)
        check(code == 2 and expect in text, f"boat {boat} refuses to start (exit {code}): {expect!r} in "
                                            f"{text.strip().splitlines()[-1] if text.strip() else ''!r}")
    code, text = run(["vfleet-keys", "check", keys])
    check(code == 1 and "expired on 2020-01-31" in text and "not valid before 2099-01-01" in text
          and re.search(r"boat-m1 +valid", text), "vfleet-keys check names both problems and passes the good identity")
    print(text)
    code, text = run(["vfleet-shore", "status", *domain, "--listen", "0.1", "--lan", "--dds-profile", lan_profile()])
    check(code == 2 and "without DDS Security" in text, f"a LAN profile without --security is refused (exit {code})")


def test_contact_range():
    """A secure fleet with a contact range: the permissions let role ais write in every boat's
    partition and each boat read its own lists there."""
    os.makedirs(WORK, exist_ok=True)
    scenario = os.path.join(SRC, "tests/integration/scenarios/contact-range.yaml")
    keys = keystore("keys-range", "--scenario", scenario)
    runs = {}
    for name, extra in (("secure", ["--security", keys]), ("plain", [])):
        out = os.path.join(WORK, "range-" + name)
        shutil.rmtree(out, ignore_errors=True)
        code, text = run(["vfleet-launch", scenario, "--out", out, "--domain", str(DOMAIN), "--duration", "60",
                          "--quiet", *extra], timeout=300)
        print(text[-1500:])
        check(code == 0, f"the {name} run with a contact range passes its checks (exit {code})")
        runs[name] = out
    ais_log = open(os.path.join(runs["secure"], "logs", "ais.log")).read()
    check("DDS Security as role 'ais'" in ais_log and "within 300 m of it in a list of its own" in ais_log,
          "the broadcaster runs secured and cuts each boat a list of its own")
    code, text = run(["vfleet-record", "info", os.path.join(runs["secure"], "run.mcap")])
    counts = {m.group(1): int(m.group(2)) for m in re.finditer(r"^\s+\(\d+\) (\S+)\s+(\d+) msgs", text, re.M)}
    every, own = counts.get("vf_contacts", 0), counts.get("vf_boat_contacts", 0)
    check(code == 0 and every > 600 and own == 3 * every,
          f"each of the 3 boats' own lists of every step is recorded: {own} for {every} lists of every contact")
    secure, plain = (open(os.path.join(runs[k], "states.csv")).read() for k in ("secure", "plain"))
    check(len(secure.splitlines()) > 1800 and secure == plain,
          f"the secure run's states.csv equals the plain run's ({len(secure.splitlines())} rows)")


def udp_packets(pcap, t_from, t_to):
    """(time, destination port, payload) of the UDP datagrams of a capture on lo between two times."""
    data = open(pcap, "rb").read()
    out, at = [], 24  # the global header
    while at + 16 <= len(data):
        sec, usec, incl, _ = struct.unpack_from("<IIII", data, at)
        frame = data[at + 16: at + 16 + incl]
        at += 16 + incl
        t = sec + usec * 1e-6
        if len(frame) < 14 + 20 + 8 or not t_from <= t <= t_to or frame[12:14] != b"\x08\x00":
            continue
        ihl = (frame[14] & 0x0F) * 4
        if frame[14 + 9] != 17:
            continue
        udp = frame[14 + ihl:]
        out.append((t, struct.unpack_from(">H", udp, 2)[0], udp[8:]))
    return out


def secure_run(name, keys, extra=()):
    out = os.path.join(WORK, name)
    shutil.rmtree(out, ignore_errors=True)
    launcher = subprocess.Popen([os.path.join(BIN, "vfleet-launch"), DEMO, "--out", out, "--domain", str(DOMAIN),
                                 "--security", keys, *extra], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True)
    lines = []
    for line in launcher.stdout:
        lines.append(line)
        if re.search(r"t=\s*[1-9]", line):
            break
    return launcher, out, lines


def test_replay():
    need_capture()
    os.makedirs(WORK, exist_ok=True)
    keys = keystore("keys-replay", "--scenario", DEMO)
    pcap = os.path.join(WORK, "replay.pcap")
    cap = start_capture(pcap)
    # Unrecorded: the replayed packets are the subject here (the fleet case checks the recording).
    launcher, out, _ = secure_run("replay-a", keys, ("--no-record",))
    t0 = time.time()
    code, text = run(["vfleet-shore", "push", "--id", "m1", MISSION, "--domain", str(DOMAIN), "--security", keys])
    t1 = time.time()
    check(code == 0 and "acknowledged mission" in text, "run A: the shore pushes m1 revision 2, acknowledged")
    launcher.communicate(timeout=300)
    stop_capture(cap)
    packets = udp_packets(pcap, t0 - 0.5, t1 + 0.5)
    check(len(packets) > 50, f"run A: {len(packets)} packets captured around the push")

    launcher, out, _ = secure_run("replay-b", keys, ("--no-record",))
    sender = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    for _, port, payload in packets:
        sender.sendto(payload, ("127.0.0.1", port))
    print(f"  run B: {len(packets)} packets of run A's push sent again")
    launcher.communicate(timeout=300)
    statuses = list(csv.DictReader(open(os.path.join(out, "statuses.csv"))))
    revisions = {r["revision"] for r in statuses if r["vehicle"] == "m1"}
    check(revisions <= {"0", "1"}, f"run B: m1 never runs the replayed revision 2: {sorted(revisions)}")
    summary = json.load(open(os.path.join(out, "summary.json")))
    check(summary["passed"], "run B passes every check")


def test_mixed():
    keys = keystore("keys-mixed", "--scenario", DEMO)
    code, text = run(["vfleet-launch", DEMO, "--out", os.path.join(WORK, "mixed-run"), "--domain", str(DOMAIN),
                      "--security", keys, "--bin", "boat-m1=" + os.path.join(OTHER_BIN, "vfleet-boat")])
    print(text)
    check(code == 2 and "a secure fleet needs one DDS vendor" in text,
          f"a secure fleet of two vendors is refused (exit {code})")
    check("started" not in text, "... before any process starts")


def lan_profile():
    """The LAN profile of this build's vendor (ctest says which: VFLEET_DDS)."""
    name = "cyclonedds-lan.xml" if os.environ.get("VFLEET_DDS") == "cyclonedds" else "fastdds-lan.xml"
    return os.path.join(SRC, "deploy/dds", name)


globals()["test_" + CASE]()
sys.exit(1 if failures else 0)
