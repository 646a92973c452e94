#!/usr/bin/env python3
"""What the live view costs: 50 boats among 500 moving obstacles in real time
(tests/bench/ring_fleet.py), launched with `--view` and recorded, watched by a headless Chromium
page (tests/js/view_check.mjs, which measures the updates the page renders a second) and by a
stream client of this script (frames and bytes a second of /api/stream, and the size of one
/api/fleet), vfleet-view's CPU read from /proc meanwhile; then the same run's run.mcap replayed
by vfleet-view and watched alike, where the view and the page have the machine to themselves.

Prints one table, a row each: updates a second rendered by the page, frames and bytes a second on
the stream, bytes of one update, vfleet-view's CPU (% of one core) and resident memory, and the
live fleet's late steps.

Usage: view_cost.py BIN_DIR SOURCE_DIR WORK_DIR [SIM_SECONDS] [BOATS] [OBSTACLES]
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import urllib.request

from ring_fleet import ring_fleet, ring_obstacles

BIN, SRC, WORK = sys.argv[1:4]
SIM_S = float(sys.argv[4]) if len(sys.argv) > 4 else 60
BOATS = int(sys.argv[5]) if len(sys.argv) > 5 else 50
OBSTACLES = int(sys.argv[6]) if len(sys.argv) > 6 else 500
TICK = os.sysconf("SC_CLK_TCK")


def cpu_s(pid):
    fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICK


def rss_mb(pid):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return 0.0


def pid_of(program, out_dir):
    """The pid of `program` started for this run (its command line names the run folder)."""
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            cmd = open(f"/proc/{pid}/cmdline").read().split("\0")
        except OSError:
            continue
        if cmd and cmd[0].endswith("/" + program) and any(out_dir in a for a in cmd):
            return int(pid)
    return None


def stream_sample(url, seconds):
    """(frames, bytes) read from /api/stream in `seconds`."""
    frames, size = 0, 0
    deadline = time.monotonic() + seconds
    with urllib.request.urlopen(url + "api/stream", timeout=10) as r:
        while time.monotonic() < deadline:
            line = r.readline()
            size += len(line)
            if line.startswith(b"event: fleet"):
                frames += 1
    return frames, size


def wait_url(url_file, timeout, alive):
    deadline = time.monotonic() + timeout
    while not (os.path.exists(url_file) and open(url_file).read().strip()) and time.monotonic() < deadline and alive():
        time.sleep(0.2)
    return open(url_file).read().strip() if os.path.exists(url_file) else None


def wait_under_way(url, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        fleet = json.loads(urllib.request.urlopen(url + "api/fleet", timeout=10).read())
        if len(fleet["boats"]) == BOATS and fleet["t_s"] > 3:
            return True
        time.sleep(0.5)
    return False


def measure(url, view_pid, shot):
    """The page's and a stream client's figures, and vfleet-view's CPU meanwhile."""
    one_update = len(urllib.request.urlopen(url + "api/fleet", timeout=10).read())
    cpu0, t0 = cpu_s(view_pid), time.monotonic()
    page = subprocess.Popen(["node", os.path.join(SRC, "tests/js/view_check.mjs"), url, str(BOATS), shot],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    frames, size = stream_sample(url, 10)
    page_text = page.communicate(timeout=120)[0]
    cpu1, t1 = cpu_s(view_pid), time.monotonic()
    print(page_text)
    rate = next((l.split()[1] for l in page_text.splitlines() if l.startswith("rate:")), "?")
    return {"rate": rate, "frames": frames / 10, "kBps": size / 10 / 1000, "update_kB": one_update / 1000,
            "cpu": 100 * (cpu1 - cpu0) / (t1 - t0), "rss": rss_mb(view_pid), "page_ok": page.returncode == 0}


def main():
    os.makedirs(WORK, exist_ok=True)
    name = f"view-{BOATS}-{OBSTACLES}"
    path = os.path.join(WORK, name + ".yaml")
    open(path, "w").write("\n".join(ring_fleet(name, BOATS, "realtime", SIM_S) + ring_obstacles(BOATS, OBSTACLES)) + "\n")
    out = os.path.join(WORK, name)
    shutil.rmtree(out, ignore_errors=True)  # an old run's view.url would be taken for this one's
    print(f"{name}: {BOATS} boats, {OBSTACLES} obstacles, {SIM_S:.0f} s in real time, with --view...", file=sys.stderr,
          flush=True)
    launch = subprocess.Popen([os.path.join(BIN, "vfleet-launch"), path, "--out", out, "--quiet", "--view", "127.0.0.1:0"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    url = wait_url(os.path.join(out, "logs/view.url"), 120, lambda: launch.poll() is None)
    wait_under_way(url, 120)
    live = measure(url, pid_of("vfleet-view", out), os.path.join(out, "view-live.png"))
    launch.communicate(timeout=int(SIM_S) * 4 + 300)
    late = next((l for l in open(os.path.join(out, "logs/physics.log")) if "late steps" in l), "").strip()
    live["fleet"] = late[late.find("finished"):] if late else "?"

    # The same run replayed: the view and the page alone on the machine.
    url_file = os.path.join(WORK, "replay.url")
    if os.path.exists(url_file):
        os.remove(url_file)
    print(f"{name}: its run.mcap replayed by vfleet-view...", file=sys.stderr, flush=True)
    view = subprocess.Popen([os.path.join(BIN, "vfleet-view"), out, "--listen", "127.0.0.1:0", "--url-file", url_file],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    url = wait_url(url_file, 120, lambda: view.poll() is None)
    wait_under_way(url, 60)
    replay = measure(url, view.pid, os.path.join(out, "view-replay.png"))
    replay["fleet"] = "(replay)"
    view.send_signal(signal.SIGINT)
    view.communicate(timeout=30)

    print("| watching | page updates/s | stream frames/s | stream kB/s | one update kB | vfleet-view CPU | its RSS | fleet |")
    print("|---|---|---|---|---|---|---|---|")
    for what, m in (("live, the fleet on the same 2 cores", live), ("its replay, the view alone", replay)):
        print(f"| {what} | {m['rate']} | {m['frames']:.1f} | {m['kBps']:.0f} | {m['update_kB']:.1f} | {m['cpu']:.0f} % | "
              f"{m['rss']:.0f} MB | {m['fleet']} |")
    print(f"({BOATS} boats, {OBSTACLES} obstacles; one headless Chromium page and one stream client watching)")


if __name__ == "__main__":
    main()
