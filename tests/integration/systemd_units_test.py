#!/usr/bin/env python3
"""The systemd units of deploy/systemd/, as installed by `cmake --install` (into a scratch root,
DESTDIR): `systemd-analyze verify` accepts them, and their command lines, expanded as systemd
expands them (Environment=, then EnvironmentFile=, %i, ${VAR} as one word, $VAR split), bring up
the installed programs on the installed loopback profile: the shore station pushes the boat its
mission and the boat acknowledges it, over DDS. A second boat under the same id exits 2, the
status the units do not restart (RestartPreventExitStatus=2). SIGTERM ends each within a second.

Usage: systemd_units_test.py BUILD_DIR SOURCE_DIR WORK_DIR
Exit 0 pass, 1 fail.
"""
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time

BUILD, SRC, WORK = (os.path.abspath(a) for a in sys.argv[1:4])
DOMAIN = 170
ROOT = os.path.join(WORK, "systemd-root")
PREFIX = "/usr/local"
failures = []


def check(condition, what):
    print(("PASS " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


def rooted(text):
    """The unit's paths moved into the scratch root."""
    return text.replace(PREFIX + "/", ROOT + PREFIX + "/").replace("/etc/vfleet/", ROOT + "/etc/vfleet/")


def read_env_file(path):
    env = {}
    for line in open(path):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        key, _, value = line.partition("=")
        env[key.strip()] = " ".join(shlex.split(value)) if value.strip() else ""
    return env


def service_section(unit_text):
    return re.search(r"^\[Service\]\n(.*?)(?=^\[|\Z)", unit_text, re.M | re.S).group(1)


def expand(unit_text, instance):
    """ExecStart's argv and the environment, as systemd builds them."""
    env = {}
    exec_start = None
    for line in service_section(unit_text).splitlines():
        key, _, value = line.partition("=")
        if key == "Environment":
            k, _, v = value.partition("=")
            env[k] = v
        elif key == "EnvironmentFile":
            optional = value.startswith("-")
            path = value.lstrip("-").replace("%i", instance)
            if os.path.exists(path):
                env.update(read_env_file(path))
            elif not optional:
                raise FileNotFoundError(path)
        elif key == "ExecStart":
            exec_start = value
    argv = []
    for word in exec_start.replace("%i", instance).split():
        braced = re.fullmatch(r"\$\{(\w+)\}", word)
        bare = re.fullmatch(r"\$(\w+)", word)
        if braced:
            argv.append(env.get(braced.group(1), ""))
        elif bare:
            argv.extend(env.get(bare.group(1), "").split())
        else:
            argv.append(re.sub(r"\$\{(\w+)\}", lambda m: env.get(m.group(1), ""), word))
    return argv, env


def start(argv, env, log):
    full_env = dict(os.environ)
    full_env.update(env)
    return subprocess.Popen(argv, env=full_env, stdout=open(log, "w"), stderr=subprocess.STDOUT)


def wait_for(path, pattern, seconds):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if os.path.exists(path) and re.search(pattern, open(path).read()):
            return True
        time.sleep(0.05)  # polling a log file for a line: the condition itself is awaited
    return False


def stop_within(process, seconds):
    process.send_signal(signal.SIGTERM)
    started = time.monotonic()
    try:
        code = process.wait(timeout=5)
    except subprocess.TimeoutExpired:
        process.kill()
        return None, 5.0
    return code, time.monotonic() - started


def main():
    shutil.rmtree(ROOT, ignore_errors=True)
    install = subprocess.run(["cmake", "--install", BUILD, "--prefix", PREFIX], env=dict(os.environ, DESTDIR=ROOT),
                             capture_output=True, text=True)
    check(install.returncode == 0, "cmake --install puts the programs, profiles and units in place")
    if install.returncode != 0:
        print(install.stdout, install.stderr)
        return
    units_dir = os.path.join(ROOT + PREFIX, "lib/systemd/system")
    shipped = sorted(os.listdir(units_dir))
    check(shipped == ["vfleet-ais.service", "vfleet-boat@.service", "vfleet-shore.service"], f"units installed: {shipped}")

    # The configuration an operator writes, from the shipped examples.
    etc = os.path.join(ROOT, "etc/vfleet")
    os.makedirs(etc)
    examples = os.path.join(ROOT + PREFIX, "share/vfleet/systemd")
    scenario = os.path.join(SRC, "tests/integration/scenarios/unit-files.yaml")
    fleet_env = open(os.path.join(examples, "vfleet.env")).read()
    fleet_env = re.sub(r"^VFLEET_DOMAIN=.*$", f"VFLEET_DOMAIN={DOMAIN}", fleet_env, flags=re.M)
    fleet_env = re.sub(r"^VFLEET_SCENARIO=.*$", f"VFLEET_SCENARIO={scenario}", fleet_env, flags=re.M)
    open(os.path.join(etc, "vfleet.env"), "w").write(rooted(fleet_env))
    shutil.copy(os.path.join(examples, "boat.env"), os.path.join(etc, "boat-m1.env"))

    # The units with their paths in the scratch root, the boat's as instance m1.
    staged = os.path.join(WORK, "systemd-units")
    shutil.rmtree(staged, ignore_errors=True)
    os.makedirs(staged)
    units = {}
    for name, as_name, instance in (("vfleet-boat@.service", "vfleet-boat@m1.service", "m1"),
                                    ("vfleet-shore.service", "vfleet-shore.service", ""),
                                    ("vfleet-ais.service", "vfleet-ais.service", "")):
        text = rooted(open(os.path.join(units_dir, name)).read())
        path = os.path.join(staged, as_name)
        open(path, "w").write(text)
        units[as_name] = (text, instance, path)
        check(re.search(r"^Restart=on-failure$", text, re.M) is not None, f"{name}: Restart=on-failure")
    verify = subprocess.run(["systemd-analyze", "verify", "--man=no", *[u[2] for u in units.values()]],
                            capture_output=True, text=True)
    check(verify.returncode == 0 and not verify.stderr.strip(),
          f"systemd-analyze verify accepts the units: {verify.stderr.strip() or 'no complaint'}")

    logs = os.path.join(WORK, "systemd-logs")
    shutil.rmtree(logs, ignore_errors=True)
    os.makedirs(logs)
    procs = {}
    for name in ("vfleet-boat@m1.service", "vfleet-ais.service", "vfleet-shore.service"):
        text, instance, _ = units[name]
        argv, env = expand(text, instance)
        print(f"  {name}: {' '.join(argv)}")
        check(argv[0].startswith(ROOT + PREFIX + "/bin/"), f"{name} runs the installed program")
        procs[name] = start(argv, env, os.path.join(logs, name + ".log"))
    boat_log = os.path.join(logs, "vfleet-boat@m1.service.log")
    shore_log = os.path.join(logs, "vfleet-shore.service.log")
    profile = ROOT + PREFIX + "/share/vfleet/dds/"
    check(wait_for(boat_log, r"up on domain %d .*" % DOMAIN + re.escape(profile) + r"\w+-loopback\.xml.*\[verified\]", 20),
          "the boat is up on the installed loopback profile, verified")
    check(wait_for(shore_log, r"m1: acknowledged mission 'm1-east-then-loiter' revision 1", 30),
          "the shore pushed the boat its mission, and the boat acknowledged it")
    check(wait_for(os.path.join(logs, "vfleet-ais.service.log"), r"broadcasting .* on domain %d" % DOMAIN, 20),
          "the broadcaster is up on the fleet's domain")

    # A second boat under the same id: refused with the status the units do not restart.
    check(wait_for(boat_log, r"holds boat id 'm1'", 20), "the boat holds its id")
    text, _, _ = units["vfleet-boat@m1.service"]
    argv, env = expand(text, "m1")
    twin = start(argv, env, os.path.join(logs, "twin.log"))
    try:
        code = twin.wait(timeout=20)
    except subprocess.TimeoutExpired:
        twin.kill()
        code = None
    prevented = re.search(r"^RestartPreventExitStatus=(\d+)$", text, re.M)
    check(code == 2 and prevented and prevented.group(1) == "2",
          f"a second boat m1 exits {code}, which the unit does not restart")

    for name, p in procs.items():
        alive = p.poll() is None
        code, took = stop_within(p, 1.0)
        check(alive and code == 0 and took < 1.0, f"{name}: SIGTERM ends it in {took:.2f} s, exit {code}")
    for name in os.listdir(logs):
        print(f"--- {name}\n" + open(os.path.join(logs, name)).read()[-1500:])


main()
print("RESULT:", "PASS" if not failures else "FAIL (" + "; ".join(failures) + ")")
sys.exit(0 if not failures else 1)
