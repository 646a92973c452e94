#!/usr/bin/env python3
"""vfleet-view with a real fleet and a real browser.

  live     vfleet-launch fleet-demo.yaml --clock scaled:4 --view 127.0.0.1:0: the launcher prints
           the view's URL; the server listens on 127.0.0.1 only; a headless Chromium
           (tests/js/view_check.mjs, puppeteer-core driving Debian's chromium) sees the four boats
           moving at about 10 updates a second, draws the field of a selected boat, and loads
           nothing from anywhere but the view; GET /api/fleet returns the four boats with the
           fields the API promises, /api/field a grid of finite vectors (a sailboat's with its
           no-go cone), and malformed or unknown queries a 4xx with a message.
  replay   vfleet-view RUN_DIR plays that run's run.mcap again: the same four boats, simulated time
           moving on, source "replay".
  bad      a file that is not MCAP, a run folder without run.mcap, a malformed --listen: exit 2
           with a message that names the problem, nothing served.

Usage: view_test.py BIN_DIR SOURCE_DIR WORK_DIR
"""
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request

BIN, SRC, WORK = sys.argv[1:4]
DEMO = os.path.join(SRC, "deploy/scenarios/fleet-demo.yaml")
CHECKER = os.path.join(SRC, "tests/js/view_check.mjs")
BOATS = ["m1", "m2", "s1", "s2"]
failures = []


def check(condition, what):
    print(("PASS " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


def get(url):
    """(status, parsed JSON body) of a GET; loopback only."""
    assert url.startswith("http://127.0.0.1:"), url
    try:
        with urllib.request.urlopen(url, timeout=10) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read() or b"null")


def wait_for_file(path, timeout, alive):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and alive():
        if os.path.exists(path) and open(path).read().strip():
            return open(path).read().strip()
        time.sleep(0.1)
    return None


def wait_for(condition, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.2)
    return None


def listening_address(port):
    """The local address a TCP socket listening on `port` is bound to ('127.0.0.1', '0.0.0.0', ...)."""
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        for line in open(table).read().splitlines()[1:]:
            local, state = line.split()[1], line.split()[3]
            host, p = local.split(":")
            if int(p, 16) == port and state == "0A":
                if len(host) == 8:
                    return ".".join(str(int(host[i:i + 2], 16)) for i in (6, 4, 2, 0))
                return host
    return None


def test_live(out):
    shutil.rmtree(out, ignore_errors=True)
    launch = subprocess.Popen([os.path.join(BIN, "vfleet-launch"), DEMO, "--out", out, "--clock", "scaled:4",
                               "--duration", "80", "--view", "127.0.0.1:0", "--progress-every", "5"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        url = wait_for_file(os.path.join(out, "logs/view.url"), 60, lambda: launch.poll() is None)
        check(url is not None and url.startswith("http://127.0.0.1:"), f"the view serves on 127.0.0.1 ({url})")
        if not url:
            return
        port = int(url.rsplit(":", 1)[1].strip("/"))
        check(listening_address(port) == "127.0.0.1", f"its socket is bound to 127.0.0.1 only ({listening_address(port)})")
        moving = wait_for(lambda: (lambda f: f if len(f["boats"]) == 4 and f["t_s"] > 2 and all(
            b["mode"] == "auto" for b in f["boats"]) else None)(get(url + "api/fleet")[1]), 60)
        check(moving is not None, "GET /api/fleet: four boats under way in auto mode")
        if not moving:
            return
        p = subprocess.run(["node", CHECKER, url, "4", os.path.join(out, "view.png")], capture_output=True, text=True,
                           timeout=120)
        print(p.stdout, p.stderr)
        check(p.returncode == 0, "headless Chromium sees the four boats move, the field drawn, nothing loaded from elsewhere")

        status, fleet = get(url + "api/fleet")
        check(status == 200 and sorted(b["id"] for b in fleet["boats"]) == BOATS, "GET /api/fleet lists m1 m2 s1 s2")
        b = fleet["boats"][0]
        keys = {"id", "kind", "x_m", "y_m", "heading_deg", "speed_mps", "phase", "mode", "revision"}
        check(keys <= set(b) and b["revision"] == 1 and b["phase"] != "", f"a boat has {sorted(keys)}: {b}")
        intents = [b["intent"] for b in fleet["boats"]]
        check(all(i is not None and math.isfinite(i["course_deg"]) and i["speed_mps"] > 0 for i in intents),
              f"every boat under way shows its intent (the velocity its controller steers for): {intents}")
        check(fleet["source"] == "live" and fleet["wind"] is not None, "a live picture with the wind")
        check(len(fleet["contacts"]) == 2 and all({"id", "x_m", "y_m", "course_deg", "speed_mps", "stale"} <= set(c)
                                                  for c in fleet["contacts"]),
              f"the scenario's two obstacles as contacts: {[c['id'] for c in fleet['contacts']]}")
        status, field = get(url + "api/field?boat=s1&extent=100&grid=11")
        ok = status == 200 and len(field["samples"]) == 121 and all(math.isfinite(v) for s in field["samples"] for v in s)
        check(ok, "GET /api/field?boat=s1&grid=11: 121 finite samples")
        if ok:
            xs = sorted({round(s[0], 6) for s in field["samples"]})
            check(len(xs) == 11 and abs((xs[-1] - xs[0]) - 100) < 1e-6, "the samples span the extent asked for")
            check(field["no_go"] is not None and field["no_go"]["half_angle_deg"] > 0, f"a sailboat's no-go cone: {field['no_go']}")
            check(len(field["streamline"]) > 2 and field["tree"].strip() != "", "its streamline and its tree")
        for query, code in (("api/field?boat=nobody", 404), ("api/field?boat=s1&grid=abc", 400),
                            ("api/field?boat=s1&grid=1000", 400), ("api/mission?boat=nobody", 404)):
            status, body = get(url + query)
            check(status == code and isinstance(body, dict) and body.get("error"), f"GET /{query}: {status} {body}")
        status, mission = get(url + "api/mission?boat=m1")
        check(status == 200 and mission["name"] == "m1-east-then-loiter" and mission["circles"],
              "GET /api/mission?boat=m1: its mission, with the circle its transition waits for")
        status, events = get(url + "api/events?since=0")
        check(status == 200 and sum(e["kind"] == "mission_accepted" for e in events["events"]) == 4,
              "GET /api/events: each boat's mission_accepted")
    finally:
        try:
            text = launch.communicate(timeout=120)[0]
        except subprocess.TimeoutExpired:
            launch.kill()
            text = launch.communicate()[0]
    print(text[-2500:])
    check("live view: http://127.0.0.1:" in text, "vfleet-launch prints the view's URL")


def serve(args, ready_timeout=30):
    """Starts vfleet-view with `args`; returns (process, url or None)."""
    url_file = os.path.join(WORK, "view.url")
    if os.path.exists(url_file):
        os.remove(url_file)
    p = subprocess.Popen([os.path.join(BIN, "vfleet-view"), *args, "--listen", "127.0.0.1:0", "--url-file", url_file],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return p, wait_for_file(url_file, ready_timeout, lambda: p.poll() is None)


def test_replay(out):
    p, url = serve([out, "--speed", "20"])
    try:
        check(url is not None, f"vfleet-view {out} serves the recorded run")
        if not url:
            return
        first = wait_for(lambda: (lambda f: f if len(f["boats"]) == 4 else None)(get(url + "api/fleet")[1]), 20)
        later = first and wait_for(lambda: (lambda f: f if f["t_s"] > first["t_s"] + 2 else None)(get(url + "api/fleet")[1]), 20)
        check(bool(first) and sorted(b["id"] for b in first["boats"]) == BOATS and first["source"] == "replay",
              "the replay shows the run's four boats, as a replay")
        check(bool(later), f"simulated time moves on in the replay ({first and first['t_s']} -> {later and later['t_s']})")
        for query, code in (("api/mission?boat=%FF", 404), ("api/events?since=1e300", 200),
                            ("api/field?boat=s1&extent=nan", 400), ("api/field?boat=s1&grid=2.5", 400),
                            ("api/field?boat=s1&extent=0x10", 400), ("api/field?boat=s1&extent=%20100", 400)):
            status, body = get(url + query)
            check(status == code and isinstance(body, dict), f"GET /{query}: {status}")
        # Eight pages may stream at once; a ninth is told so, and the server stops with them open.
        streams = [urllib.request.urlopen(url + "api/stream", timeout=10) for _ in range(8)]
        check(all(s.readline().startswith(b"event: fleet") for s in streams), "eight streams at once each get the fleet")
        status, body = get(url + "api/stream")
        check(status == 503 and "8 pages" in body.get("error", ""), f"a ninth stream is refused: {status} {body}")
    finally:
        p.send_signal(signal.SIGINT)
        try:
            text = p.communicate(timeout=30)[0]
        except subprocess.TimeoutExpired:
            p.kill()
            text = p.communicate()[0]
            check(False, "vfleet-view stops within 30 s of Ctrl-C with streams open")
    check(p.returncode == 0, f"the replay stops on Ctrl-C with exit 0, eight streams open ({p.returncode})")
    print(text[-1500:])


def test_bad_input():
    junk = os.path.join(WORK, "junk.mcap")
    with open(junk, "wb") as f:
        f.write(b"not an mcap file at all\n" * 10)
    empty_dir = os.path.join(WORK, "no-recording")
    os.makedirs(empty_dir, exist_ok=True)
    for args, words in (([junk], "junk.mcap"), ([empty_dir], "run.mcap"), (["--listen", "8080"], "HOST:PORT"),
                        (["--listen", "127.0.0.1:99999"], "port")):
        p = subprocess.run([os.path.join(BIN, "vfleet-view"), *args], capture_output=True, text=True, timeout=30)
        check(p.returncode == 2 and words in p.stderr, f"vfleet-view {' '.join(args)}: exit 2 naming {words!r} "
                                                        f"({p.returncode}: {p.stderr.strip()[:160]})")


def main():
    os.makedirs(WORK, exist_ok=True)
    if not os.path.isfile("/usr/bin/chromium") or not os.path.isdir(os.path.join(SRC, "tests/js/node_modules/puppeteer-core")):
        check(False, "Debian's chromium and tests/js's puppeteer-core are installed (deploy/setup.sh)")
    else:
        out = os.path.join(WORK, "live")
        test_live(out)
        test_replay(out)
    test_bad_input()
    print(f"{'FAILED' if failures else 'passed'}: {len(failures)} failure(s)")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
