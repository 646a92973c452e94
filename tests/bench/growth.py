#!/usr/bin/env python3
"""Cost as the work grows: lock-step fleets of 1 to 100 boats among 0 to 1000 moving contacts,
at a 10 Hz control rate, on one or more builds. For each run, measured over the stepping only
(from physics' own start and end, start-up and discovery excluded):
  - wall time per step;
  - CPU per step of physics, of the broadcaster and of the mean boat (from /proc, sampled);
  - peak resident memory of physics, the broadcaster and the mean boat (vfleet-launch's summary);
  - bytes per step on the loopback interface (/proc/net/dev, everything on lo: the DDS traffic).
Then the growth exponent of wall time per step in boats (least squares of log-log, per build and
contact count): 1 is linear.

Usage: growth.py WORK_DIR SIM_SECONDS BOATS_LIST CONTACTS_LIST BIN_DIR [BIN_DIR...]
  e.g. growth.py out/bench/growth 30 1,10,30,50,100 0,100,1000 build/bin build-cyclone/bin
An entry N@R of CONTACTS_LIST is N contacts with a contact range of R m (scenario ais.range_m):
each boat then gets the contacts within R of it in a list of its own.
Runs are recorded (run.mcap, as vfleet-launch does by default) only with VFLEET_GROWTH_RECORD=1.
"""
import json
import math
import os
import re
import subprocess
import sys
import threading
import time

from ring_fleet import ring_fleet, ring_obstacles

HZ = os.sysconf("SC_CLK_TCK")
# A lock-step wait that ran out, or a boat its watchdog took over (physics.log): not a clean run.
LATE = re.compile(r"timed out after|going on without")


def lo_bytes():
    for line in open("/proc/net/dev"):
        name, _, rest = line.partition(":")
        if name.strip() == "lo":
            return int(rest.split()[0])  # received on lo = sent on lo
    return 0


def children(pid):
    out = []
    try:
        for tid in os.listdir(f"/proc/{pid}/task"):
            out += [int(c) for c in open(f"/proc/{pid}/task/{tid}/children").read().split()]
    except OSError:
        pass
    return out


def cpu_ticks(pid):
    try:
        fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
        return int(fields[11]) + int(fields[12])  # utime + stime
    except (OSError, IndexError):
        return None


def role(pid):
    try:
        argv = open(f"/proc/{pid}/cmdline").read().split("\0")
    except OSError:
        return None
    exe = os.path.basename(argv[0])
    if exe == "vfleet-boat":
        return "boat-" + argv[argv.index("--id") + 1] if "--id" in argv else "boat"
    return {"vfleet-physics": "physics", "vfleet-ais": "ais"}.get(exe)


class Sampler(threading.Thread):
    """Every 20 ms: the time, lo's byte count and the CPU ticks of each of the launcher's children."""

    def __init__(self, launcher_pid):
        super().__init__(daemon=True)
        self.pid, self.samples, self.done, self.roles = launcher_pid, [], False, {}

    def run(self):
        while not self.done:
            ticks = {}
            for c in children(self.pid):
                if c not in self.roles:
                    self.roles[c] = role(c)
                t = cpu_ticks(c)
                if t is not None and self.roles[c]:
                    ticks[self.roles[c]] = t
            self.samples.append((time.time(), lo_bytes(), ticks))
            time.sleep(0.02)

    def between(self, t0, t1):
        """lo bytes and CPU ticks per role from the last sample before t0 to the first after t1."""
        before = [s for s in self.samples if s[0] <= t0]
        after = [s for s in self.samples if s[0] >= t1]
        if not before or not after:
            return None
        a, b = before[-1], after[0]
        cpu = {r: (b[2][r] - a[2][r]) / HZ for r in b[2] if r in a[2]}
        return b[1] - a[1], cpu, b[0] - a[0]


def wall_clock(stamp, day):
    h, m, s = stamp.split(":")
    return day + int(h) * 3600 + int(m) * 60 + float(s)


def build_name(bin_dir):
    """build/bin -> build, build-cyclone/bin -> build-cyclone, /tmp/x -> x."""
    path = os.path.abspath(bin_dir)
    return os.path.basename(os.path.dirname(path) if os.path.basename(path) == "bin" else path)


def run_one(bin_dir, work, boats, contacts, sim_s, domain):
    count, _, range_m = contacts.partition("@")
    name = f"growth-{boats}b-{count}c" + (f"-{range_m}m" if range_m else "")
    path = os.path.join(work, name + ".yaml")
    lines = ring_fleet(name, boats, "lockstep", sim_s)
    lines += ring_obstacles(boats, int(count)) if int(count) else []
    lines += [f"ais: {{range_m: {range_m}}}"] if range_m else []
    open(path, "w").write("\n".join(lines) + "\n")
    out = os.path.join(work, build_name(bin_dir) + "-" + name)
    # Discovery of a big fleet on one host takes longer than the default 30 s (about 70 s for 100
    # boats on Cyclone DDS): 2 s a boat, at least 30.
    args = [os.path.join(bin_dir, "vfleet-launch"), path, "--out", out, "--quiet", "--domain", str(domain),
            "--start-timeout", str(max(30, 2 * boats))]
    if os.environ.get("VFLEET_GROWTH_RECORD") != "1":
        args.append("--no-record")
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    sampler = Sampler(proc.pid)
    sampler.start()
    # A fleet whose boats were not discovered in time steps without them (and, with a broadcaster
    # that was not found either, waits out every step's timeout): not a figure, so it is stopped.
    physics_log = os.path.join(out, "logs", "physics.log")
    while proc.poll() is None:
        try:
            text = open(physics_log).read()
            if "(not up)" in text or LATE.search(text):
                proc.terminate()
                break
        except OSError:
            pass
        time.sleep(0.5)
    proc.communicate(timeout=600)
    sampler.done = True
    sampler.join()
    log = open(physics_log).read()
    m = re.search(r"^(\d\d:\d\d:\d\d\.\d+) \[vfleet-physics\] (\d+) steps in ([0-9.]+) s wall", log, re.M)
    late = re.search(r"(\d+) late steps", log)
    not_up = re.search(r"starting without: (.*?) \d+ state reader", log)
    if not_up and "(not up)" in not_up.group(1):
        missing = not_up.group(1).count("(not up)")
        return {"build": build_name(bin_dir), "boats": boats, "contacts": contacts,
                "error": f"{missing} of {boats} boats were not up when physics started (discovery): see {out}"}
    if not m or LATE.search(log):
        return {"build": build_name(bin_dir), "boats": boats, "contacts": contacts,
                "error": ("steps timed out waiting for boats or contacts" if LATE.search(log)
                          else "physics did not finish") + ": see " + out}
    steps, wall = int(m.group(2)), float(m.group(3))
    lt = time.localtime(sampler.samples[0][0])
    day = time.mktime((lt.tm_year, lt.tm_mon, lt.tm_mday, 0, 0, 0, 0, 0, lt.tm_isdst))
    t1 = wall_clock(m.group(1), day)
    window = sampler.between(t1 - wall, t1)
    summary = json.load(open(os.path.join(out, "summary.json")))
    procs = summary["processes"]
    boat_procs = [v for k, v in procs.items() if k.startswith("boat-")]
    row = {"build": build_name(bin_dir), "boats": boats, "contacts": contacts, "steps": steps, "wall_s": wall,
           "ms_per_step": wall / steps * 1e3, "sim_per_wall": steps * 0.1 / wall,
           "late_steps": int(late.group(1)) if late else -1,
           "rss_mb": {"physics": procs["physics"]["max_rss_kb"] / 1024,
                      "ais": procs.get("ais", {}).get("max_rss_kb", 0) / 1024,
                      "boat": sum(b["max_rss_kb"] for b in boat_procs) / max(1, len(boat_procs)) / 1024}}
    if window:
        lo, cpu, span = window
        boat_cpu = [v for k, v in cpu.items() if k.startswith("boat")]
        row.update({"lo_bytes_per_step": lo / steps, "window_s": span,
                    "cpu_ms_per_step": {"physics": cpu.get("physics", 0) / steps * 1e3,
                                        "ais": cpu.get("ais", 0) / steps * 1e3,
                                        "boat": sum(boat_cpu) / max(1, len(boat_cpu)) / steps * 1e3,
                                        "all": sum(cpu.values()) / steps * 1e3}})
    return row


def exponent(rows):
    pts = [(math.log(r["boats"]), math.log(r["ms_per_step"])) for r in rows if "ms_per_step" in r and r["boats"] > 1]
    if len(pts) < 2:
        return None
    mx, my = sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx else None


def main():
    work, sim_s = sys.argv[1], float(sys.argv[2])
    fleets = [int(n) for n in sys.argv[3].split(",")]
    contact_counts = sys.argv[4].split(",")  # N, or N@R: N contacts within a contact range of R m
    bins = sys.argv[5:]
    os.makedirs(work, exist_ok=True)
    rows, domain = [], 120
    for bin_dir in bins:
        for contacts in contact_counts:
            for boats in fleets:
                count, _, range_m = contacts.partition("@")
                what = f"{count} contacts" + (f", a contact range of {range_m} m" if range_m else "")
                print(f"{bin_dir}: {boats} boats among {what}, {sim_s:.0f} s of lock-step...", file=sys.stderr,
                      flush=True)
                rows.append(run_one(bin_dir, work, boats, contacts, sim_s, domain))
                domain = 120 + (domain - 119) % 20
    print("\nLock-step at 10 Hz: cost per step over the stepping (start-up excluded); CPU in ms per step")
    print(f"{'build':<18} {'boats':>5} {'contacts':>8} {'ms/step':>8} {'sim/wall':>9} {'late':>5} {'CPU all':>8} "
          f"{'physics':>8} {'ais':>6} {'boat':>6} {'lo kB/step':>10} {'RSS boat MB':>11}")
    for r in rows:
        if "error" in r:
            print(f"{r['build']:<18} {r['boats']:>5} {r['contacts']:>8}  {r['error']}")
            continue
        c = r.get("cpu_ms_per_step", {})
        print(f"{r['build']:<18} {r['boats']:>5} {r['contacts']:>8} {r['ms_per_step']:>8.2f} {r['sim_per_wall']:>8.1f}x "
              f"{r['late_steps']:>5} {c.get('all', float('nan')):>8.2f} {c.get('physics', float('nan')):>8.3f} "
              f"{c.get('ais', float('nan')):>6.3f} {c.get('boat', float('nan')):>6.3f} "
              f"{r.get('lo_bytes_per_step', float('nan')) / 1024:>10.1f} {r['rss_mb']['boat']:>11.1f}")
    print("\nGrowth of wall time per step in boats (fitted exponent of ms/step ~ boats^e, fleets > 1 boat):")
    for bin_dir in bins:
        for contacts in contact_counts:
            e = exponent([r for r in rows if r.get("build") == build_name(bin_dir) and r["contacts"] == contacts])
            print(f"  {build_name(bin_dir):<18} {contacts:>5} contacts: e = {e:.2f}" if e is not None else
                  f"  {build_name(bin_dir):<18} {contacts:>5} contacts: too few runs")
    json.dump(rows, open(os.path.join(work, "growth.json"), "w"), indent=2)


if __name__ == "__main__":
    main()
