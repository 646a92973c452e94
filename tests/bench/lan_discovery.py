#!/usr/bin/env python3
"""Discovery on a LAN: how long a fleet takes to be fully matched, and how many discovery packets
it sends, for 10 and 50 participants spread over two hosts. The hosts are two network namespaces
joined by a veth pair (10.231.0.1 <-> .2, no route out), as in `integration: lan_netns`. Host A
runs vfleet-launch, its recorder, physics, the shore and about half the boats; host B the other
boats. Every process runs on the deployed LAN profiles, filled in for its host.

For each build, discovery as the profiles ship against its alternatives, in the same run:
  - Fast DDS: simple discovery announced to 120 participant indices on every host (the profile's
    maxInitialPeersRange) vs the same with fixed peers (the range cut to what one host runs, plus
    one) vs a discovery server (vfleet-launch --discovery-server 10.231.0.1:11811);
  - Cyclone DDS: unicast peers probed on 120 participant indices (MaxAutoParticipantIndex 119)
    vs fixed peers (the same cut).

Measured, from a capture in each namespace (tcpdump -i any; on the veth what the host sends, on
lo each packet once):
  - ready: from the first process's participant up (its first log line) to physics' "scenario"
    line (every boat matched and its mission acknowledged);
  - discovery packets: UDP sent to a metatraffic port (7400 + 250 d + 10 + 2 i) or to the
    server, from the first capture until ready; across the LAN (veth) and on each host's loopback;

Needs root, ip and tcpdump; prints SKIPPED otherwise. Not part of the test run.
Usage: lan_discovery.py WORK_DIR BIN_DIR [BIN_DIR ...]
"""
import os
import re
import shutil
import signal
import struct
import subprocess
import statistics
import sys
from datetime import datetime

from ring_fleet import ring_fleet

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(HERE))
WORK, BINS = sys.argv[1], sys.argv[2:]
PARTICIPANTS = tuple(int(p) for p in os.environ.get("VFLEET_BENCH_LAN_PARTICIPANTS", "10,50").split(","))
SERVICES = 4  # launch, record, physics, shore (no obstacles: no broadcaster)
DOMAIN = 96  # its ports (31400 + ...) stay below the ephemeral range, 32768 on
SERVER_PORT = 11811
ADDRESS = {"a": "10.231.0.1", "b": "10.231.0.2"}
SIM_S = 5
ROUNDS = int(os.environ.get("VFLEET_BENCH_LAN_ROUNDS", "3"))


def run(*argv, **kw):
    return subprocess.run(argv, capture_output=True, text=True, **kw)


class Hosts:
    """Two network namespaces joined by a veth pair; removed on exit."""

    def __init__(self):
        tag = str(os.getpid())[-6:]
        self.ns = {"a": "vfda" + tag, "b": "vfdb" + tag}
        self.dev = {"a": "vfda" + tag, "b": "vfdb" + tag}

    def __enter__(self):
        steps = [["netns", "add", self.ns["a"]], ["netns", "add", self.ns["b"]],
                 ["link", "add", self.dev["a"], "type", "veth", "peer", "name", self.dev["b"]]]
        for h in "ab":
            steps += [["link", "set", self.dev[h], "netns", self.ns[h]],
                      ["-n", self.ns[h], "addr", "add", ADDRESS[h] + "/24", "dev", self.dev[h]],
                      ["-n", self.ns[h], "link", "set", self.dev[h], "up"],
                      ["-n", self.ns[h], "link", "set", "lo", "up"]]
        for s in steps:
            r = run("ip", *s)
            if r.returncode != 0:
                self.__exit__()
                raise RuntimeError(f"ip {' '.join(s)}: {r.stderr.strip()}")
        return self

    def __exit__(self, *exc):
        for h in "ab":
            run("ip", "netns", "del", self.ns[h])

    def prefix(self, host, env):
        return ["ip", "netns", "exec", self.ns[host], "env", *[f"{k}={v}" for k, v in env.items()]]


def profiles(folder, host, interface, peer_indices):
    """The deployed LAN profiles of both vendors filled in for `host` (what a user edits), with
    discovery announced to `peer_indices` participant indices on each peer host."""
    own, other = ADDRESS[host], ADDRESS["b" if host == "a" else "a"]
    fast = open(os.path.join(SRC, "deploy/dds/fastdds-lan.xml")).read()
    fast = (fast.replace("192.168.1.10", "@OWN@").replace("192.168.1.11", other).replace("@OWN@", own)
            .replace("<maxInitialPeersRange>120<", f"<maxInitialPeersRange>{peer_indices}<"))
    cyclone = open(os.path.join(SRC, "deploy/dds/cyclonedds-lan.xml")).read()
    cyclone = (cyclone.replace('name="eth0"', f'name="{interface}"').replace("192.168.1.10", own)
               .replace("192.168.1.11", other)
               .replace("<MaxAutoParticipantIndex>119<", f"<MaxAutoParticipantIndex>{peer_indices - 1}<"))
    paths = (os.path.join(folder, f"fastdds-lan-{host}.xml"), os.path.join(folder, f"cyclonedds-lan-{host}.xml"))
    for path, text in zip(paths, (fast, cyclone)):
        open(path, "w").write(text)
    return {"VFLEET_DDS_PROFILE": paths[0], "VFLEET_CYCLONEDDS_CONFIG": paths[1]}


def seconds_of_day(stamp):
    t = datetime.strptime(stamp, "%H:%M:%S.%f")
    return t.hour * 3600 + t.minute * 60 + t.second + t.microsecond * 1e-6


def read_pcap(path):
    """(seconds of day, on loopback?, UDP destination port) of every IPv4 UDP packet captured."""
    data = open(path, "rb").read()
    if len(data) < 24:
        return []
    magic, = struct.unpack("<I", data[:4])
    endian = "<" if magic in (0xA1B2C3D4, 0xA1B23C4D) else ">"
    nano = magic in (0xA1B23C4D, 0x4D3CB2A1)
    linktype = struct.unpack(endian + "I", data[20:24])[0]
    if linktype == 276:      # LINUX_SLL2: protocol, reserved, ifindex, hatype, packet type, ...
        head, hatype_at, type_at = 20, 8, 10
    elif linktype == 113:    # LINUX_SLL: packet type, hatype, ...
        head, hatype_at, type_at = 16, 2, 1
    else:
        raise RuntimeError(f"{path}: link type {linktype}, expected Linux cooked capture (-i any)")
    out, at = [], 24
    while at + 16 <= len(data):
        sec, frac, caplen, _ = struct.unpack(endian + "IIII", data[at:at + 16])
        packet = data[at + 16:at + 16 + caplen]
        at += 16 + caplen
        if len(packet) < head + 28:
            continue
        hatype, = struct.unpack(">H", packet[hatype_at:hatype_at + 2])
        # A packet on lo is seen going out and coming in: count it once, as it comes in; on the
        # veth, what this host sends.
        outgoing = packet[type_at] == 4  # PACKET_OUTGOING
        if outgoing == (hatype == 772):
            continue
        ip = packet[head:]
        if ip[0] >> 4 != 4 or ip[9] != 17:
            continue
        port, = struct.unpack(">H", ip[(ip[0] & 15) * 4 + 2:(ip[0] & 15) * 4 + 4])
        t = datetime.fromtimestamp(sec + frac * (1e-9 if nano else 1e-6))
        out.append((t.hour * 3600 + t.minute * 60 + t.second + t.microsecond * 1e-6, hatype == 772, port))
    return out


def is_discovery(port):
    offset = port - (7400 + 250 * DOMAIN)
    return port == SERVER_PORT or (10 <= offset < 250 and offset % 2 == 0)


def capture(hosts, host, pcap):
    cap = subprocess.Popen(["ip", "netns", "exec", hosts.ns[host], shutil.which("tcpdump"), "-U", "-n", "-i", "any",
                            "-s", "96", "-w", pcap, "udp"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    said = ""
    while "listening on" not in said:
        line = cap.stderr.readline()  # "data link type LINUX_SLL2", then "listening on any"
        if not line:
            raise RuntimeError(f"tcpdump in {hosts.ns[host]}: {said.strip()}")
        said += line
    return cap


def measure(bin_dir, hosts, participants, mode, work):
    """One fleet of `participants` on the two hosts in `mode`; its figures."""
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    boats = participants - SERVICES
    on_a = max(0, participants // 2 - SERVICES)
    per_host = max(on_a + SERVICES, boats - on_a) + (1 if mode == "server" else 0)
    peer_indices = per_host + 1 if mode == "fixed" else 120  # one to spare, for a restarted process
    env = {h: profiles(work, h, hosts.dev[h], peer_indices) for h in "ab"}
    scenario = os.path.join(work, "fleet.yaml")
    open(scenario, "w").write("\n".join(ring_fleet(f"lan-{participants}", boats, "lockstep", SIM_S)) + "\n")
    bins = []
    for i in range(on_a, boats):
        wrapper = os.path.join(work, f"b{i}-on-host-b")
        open(wrapper, "w").write("#!/bin/sh\nexec " + " ".join(hosts.prefix("b", env["b"])) +
                                 f" {os.path.join(bin_dir, 'vfleet-boat')} \"$@\"\n")
        os.chmod(wrapper, 0o755)
        bins += ["--bin", f"boat-b{i}={wrapper}"]
    extra = ["--discovery-server", f"{ADDRESS['a']}:{SERVER_PORT}"] if mode == "server" else []
    pcaps = {h: os.path.join(work, f"host-{h}.pcap") for h in "ab"}
    caps = {h: capture(hosts, h, pcaps[h]) for h in "ab"}
    out = os.path.join(work, "run")
    launch = run(*hosts.prefix("a", env["a"]), os.path.join(bin_dir, "vfleet-launch"), scenario, "--out", out,
                 "--domain", str(DOMAIN), "--lan", "--insecure", "--quiet", "--start-timeout", "90", *extra, *bins,
                 timeout=600)
    for cap in caps.values():
        cap.send_signal(signal.SIGINT)
        cap.wait(timeout=30)
    logs = os.path.join(out, "logs")
    ups = []  # each process's first log line, written once its participant is up
    for name in os.listdir(logs):
        for line in open(os.path.join(logs, name), errors="replace"):
            if re.match(r"\d\d:\d\d:\d\d\.\d+ \[vfleet-", line):
                ups.append(seconds_of_day(line.split()[0]))
                break
    physics = open(os.path.join(logs, "physics.log")).read()
    ready_line = re.search(r"^(\S+) \[vfleet-physics\] scenario '", physics, re.M)
    if not ups or not ready_line:
        return {"error": f"the fleet did not start (exit {launch.returncode}); see {out}"}
    first, ready = min(ups), seconds_of_day(ready_line.group(1))
    packets = [p for h in "ab" for p in read_pcap(pcaps[h])]
    before = [p for p in packets if p[0] <= ready and is_discovery(p[2])]
    return {
        "ready_s": ready - first,
        "complete": "starting without" not in physics,
        "passed": launch.returncode == 0,
        "lan": sum(1 for p in before if not p[1]),
        "loopback": sum(1 for p in before if p[1]),
        "out": out,
    }


def vendor(bin_dir):
    help_text = run(os.path.join(bin_dir, "vfleet-launch"), "--help").stdout
    return "cyclonedds" if "Cyclone DDS XML configuration" in help_text else "fastdds"  # --dds-profile's help


def main():
    if os.geteuid() != 0 or not shutil.which("ip") or not shutil.which("tcpdump"):
        print("SKIPPED: needs root, ip and tcpdump")
        return 0
    probe = "vfdprobe" + str(os.getpid())[-5:]
    if run("ip", "netns", "add", probe).returncode != 0 or run("ip", "netns", "exec", probe, "true").returncode != 0:
        run("ip", "netns", "del", probe)
        print("SKIPPED: cannot create and enter a network namespace here (a chroot's / is no mount point)")
        return 0
    run("ip", "netns", "del", probe)
    os.makedirs(WORK, exist_ok=True)
    # The first of each build's modes is the baseline of the ratios.
    modes = {"fastdds": ("simple", "fixed", "server"), "cyclonedds": ("simple", "fixed")}
    names = {"fastdds": {"simple": "simple, 120 indices", "fixed": "simple, fixed peers", "server": "discovery server"},
             "cyclonedds": {"simple": "peers, 120 indices", "fixed": "fixed peers"}}
    print(f"Discovery across two hosts (network namespaces, veth), lock-step fleets, {SIM_S} s simulated each, "
          f"{ROUNDS} rounds (medians)")
    print(f"{'build':<14} {'particip.':>9} {'discovery':<20} {'ready s (range)':>19} {'packets: LAN':>12} "
          f"{'loopback':>9} {'total':>8}   runs")
    with Hosts() as hosts:
        for bin_dir in BINS:
            build = os.path.basename(os.path.dirname(os.path.abspath(bin_dir)))
            label = names[vendor(bin_dir)]
            for n in PARTICIPANTS:
                rows = {m: [] for m in modes[vendor(bin_dir)]}
                for k in range(ROUNDS):  # alternating, so that both modes see the same machine
                    for mode in rows:
                        r = measure(bin_dir, hosts, n, mode, os.path.join(WORK, f"{build}-{n}-{mode}-{k}"))
                        if "error" in r:
                            print(f"{build:<14} {n:>9} {label[mode]:<20} {r['error']}")
                        else:
                            rows[mode].append(r)
                medians = {}
                for mode, runs in rows.items():
                    if not runs:
                        continue
                    med = {key: statistics.median(r[key] for r in runs) for key in ("ready_s", "lan", "loopback")}
                    med["total"] = statistics.median(r["lan"] + r["loopback"] for r in runs)
                    medians[mode] = med
                    ready = sorted(r["ready_s"] for r in runs)
                    state = f"{sum(r['passed'] for r in runs)} of {len(runs)} passed"
                    if not all(r["complete"] for r in runs):
                        state += f", {sum(not r['complete'] for r in runs)} started with boats missing"
                    print(f"{build:<14} {n:>9} {label[mode]:<20} {med['ready_s']:>7.2f} ({ready[0]:.2f}-{ready[-1]:.2f}) "
                          f"{med['lan']:>12.0f} {med['loopback']:>9.0f} {med['total']:>8.0f}   {state}")
                baseline = next(iter(rows))
                for mode, alt in medians.items():
                    if mode == baseline or baseline not in medians:
                        continue
                    base = medians[baseline]
                    print(f"{'':<14} {'':>9} {mode + ' / ' + baseline:<20} "
                          f"{alt['ready_s'] / base['ready_s']:>6.2f}x {'':>11} "
                          f"{alt['lan'] / max(1, base['lan']):>11.2f}x {alt['loopback'] / max(1, base['loopback']):>8.2f}x "
                          f"{alt['total'] / max(1, base['total']):>7.2f}x")
                sys.stdout.flush()
    print("(participants: the launcher, its recorder, physics, the shore and the boats; a discovery server is one "
          "more. Packets: UDP to a metatraffic port or to the server, until ready; ready: the first process up to "
          "physics' start with every boat matched)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
