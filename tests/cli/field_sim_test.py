#!/usr/bin/env python3
"""vfleet-field sim as a user meets it: the track CSV, the plot, exit codes and messages.

Usage: field_sim_test.py VFLEET_FIELD SIM_EXAMPLES_DIR   (deploy/examples/sim)
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

binary, examples = sys.argv[1], sys.argv[2]
passed = failed = 0

COLUMNS = ["t_s", "x_m", "y_m", "heading_deg", "speed_mps", "desired_heading_deg", "field_x", "field_y",
           "rudder_deg", "sheet_deg", "thrust_n", "steering_deg"]
CIRCLE_RADIUS_M = 50.0
# The motorboat settles about 2.4 m outside the circle (its hull skids outward in the turn and
# the controller steers heading, not course); 10% of the radius leaves room for that, and not
# for a boat still spiralling in from 150 m out or circling at a wrong radius.
CIRCLE_BOUND_M = 5.0


def run(args):
    return subprocess.run([binary] + args, capture_output=True, text=True, timeout=60)


def check(name, condition, detail=""):
    global passed, failed
    if condition:
        passed += 1
    else:
        failed += 1
        print(f"FAIL {name}: {detail}")


def read_track(path):
    """(header, rows as dicts of floats), or (None, []) if there is no readable CSV."""
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            rows = [{k: float(v) for k, v in row.items()} for row in reader]
            return reader.fieldnames, rows
    except (OSError, ValueError, TypeError):
        return None, []


def example(name):
    return os.path.join(examples, name)


with tempfile.TemporaryDirectory() as tmp:
    out = lambda name: os.path.join(tmp, name)  # noqa: E731

    r = run(["sim", "--help"])
    check("sim --help exits 0 and names the options",
          r.returncode == 0 and all(w in r.stdout for w in ("--boat", "--start", "--wind", "--plot", "heading_deg")),
          r.stdout)

    # Motorboat onto the 50 m circle from 150 m outside it.
    csv_path, png = out("circle.csv"), out("circle.png")
    r = run(["sim", example("circle-from-far.yaml"), "--boat", "motorboat", "--start", "0,-200,0",
             "--duration", "900", "-o", csv_path, "--plot", png])
    check("the circle run succeeds", r.returncode == 0, r.stderr)
    check("and writes nothing on stdout", r.stdout == "", repr(r.stdout))
    lines = r.stderr.strip().splitlines()
    check("and one summary line on stderr", len(lines) == 1 and "samples" in lines[0] and "distance" in lines[0],
          r.stderr)
    header, rows = read_track(csv_path)
    check("the CSV has the documented columns", header is not None and all(c in header for c in COLUMNS), header)
    check("one row per 0.5 s from 0 to 900 s", len(rows) == 1801 and rows[0]["t_s"] == 0 and rows[-1]["t_s"] == 900,
          (len(rows), rows[-1]["t_s"] if rows else None))
    if rows:
        first, last = rows[0], rows[-1]
        check("the first row is the start pose", (first["x_m"], first["y_m"], first["heading_deg"]) == (0, -200, 0),
              first)
        r_end = math.hypot(last["x_m"], last["y_m"])
        check(f"the run ends within {CIRCLE_BOUND_M} m of the {CIRCLE_RADIUS_M} m circle",
              abs(r_end - CIRCLE_RADIUS_M) < CIRCLE_BOUND_M, r_end)
        late = [math.hypot(s["x_m"], s["y_m"]) for s in rows if s["t_s"] >= 700]
        check("and stays there for the last 200 s", all(abs(v - CIRCLE_RADIUS_M) < CIRCLE_BOUND_M for v in late),
              (min(late), max(late)))
        # The circle is turned clockwise (the `circular` atom): the angle about the centre falls.
        turned = sum(math.remainder(math.atan2(b["y_m"], b["x_m"]) - math.atan2(a["y_m"], a["x_m"]), 2 * math.pi)
                     for a, b in zip(rows, rows[1:]))
        check("clockwise, more than two laps", turned < -4 * math.pi, turned)
        check("headings are degrees in (-180, 180]", all(-180 < s["heading_deg"] <= 180 for s in rows)
              and max(abs(s["heading_deg"]) for s in rows) > 170, "")
        check("the motorboat's thrust column is filled", max(s["thrust_n"] for s in rows) > 10, "")
    check("the PNG is written", os.path.exists(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
          and os.path.getsize(png) > 10000, r.stderr)

    # A sailboat beating up to a point 1 km dead upwind.
    csv_path, svg = out("upwind.csv"), out("upwind.svg")
    r = run(["sim", example("upwind-beat.yaml"), "--boat", "sailboat", "--start", "-20,0,0", "--wind", "90,5",
             "--duration", "240", "-o", csv_path, "--plot", svg])
    check("the upwind run succeeds", r.returncode == 0, r.stderr)
    _, rows = read_track(csv_path)
    check("the SVG is written", os.path.exists(svg) and b"<svg" in open(svg, "rb").read(400), r.stderr)
    if rows:
        last = rows[-1]
        check("the sailboat reaches the upwind goal", math.hypot(last["x_m"], last["y_m"] - 1000) < 30, last)
        # A tack: the heading passes from one side of the wind (from 90 degrees) to the other on
        # a leg; count the sides of the legs the boat sails close-hauled before the goal.
        sides = [1 if s["heading_deg"] > 90 else -1 for s in rows if s["y_m"] < 950 and s["speed_mps"] > 2]
        tacks = sum(1 for a, b in zip(sides, sides[1:]) if a != b)
        check("by tacking, at least four times", tacks >= 4, tacks)
        check("never pointing inside the no-go zone once under way",
              all(abs(s["heading_deg"] - 90) >= 40 for s in rows if s["y_m"] < 950 and s["speed_mps"] > 4), "")
        check("the sail columns are filled", max(abs(s["rudder_deg"]) for s in rows) > 10
              and max(s["sheet_deg"] for s in rows) > 5, "")
        check("the wind is reported in degrees", all(s["wind_from_deg"] == 90 for s in rows), rows[0]["wind_from_deg"])

    # Gusts: seeded, so a seed reproduces a track and another seed changes it.
    def gusty(seed, name):
        r = run(["sim", example("line-sailboat.yaml"), "--boat", "sailboat", "--start", "0,-150,0", "--wind", "90,5",
                 "--gust", "1", "--seed", str(seed), "--duration", "60", "-o", out(name)])
        return r.returncode, open(out(name)).read() if os.path.exists(out(name)) else None
    a, b, c = gusty(7, "g1.csv"), gusty(7, "g2.csv"), gusty(8, "g3.csv")
    check("gusty runs succeed", a[0] == b[0] == c[0] == 0, (a[0], b[0], c[0]))
    check("the same seed gives the same track", a[1] is not None and a[1] == b[1], "")
    check("another seed another track", a[1] != c[1], "")

    # Refusals: exit 2, the option named, no track left behind.
    tree = example("circle-from-far.yaml")
    base = ["sim", tree, "--boat", "motorboat", "--start", "0,0,0", "-o", out("bad.csv")]

    def refused(name, args, option, code=2):
        r = run(args)
        check(f"{name}: exit {code}", r.returncode == code, (r.returncode, r.stderr))
        check(f"{name}: names {option}", option in r.stderr, r.stderr)
        check(f"{name}: nothing on stdout", r.stdout == "", r.stdout)
        check(f"{name}: no CSV written", not os.path.exists(out("bad.csv")), "")
        if os.path.exists(out("bad.csv")):
            os.remove(out("bad.csv"))

    sail = ["sim", tree, "--boat", "sailboat", "--start", "0,0,0", "-o", out("bad.csv")]
    refused("a sailboat without --wind", sail, "--wind")
    r = run(sail)
    check("and says why", "cannot move without wind" in r.stderr, r.stderr)
    refused("a sailboat in a calm", sail + ["--wind", "90,0"], "--wind")
    for bad in ("1,2", "1,2,3,4", "a,b,c", "1;2;3", "nan,0,0", "1,,2", ""):
        refused(f"--start '{bad}'", base[:4] + [bad] + base[5:], "--start")
    refused("no --start", base[:3] + base[5:], "--start")
    refused("a malformed --wind", base + ["--wind", "90"], "--wind")
    refused("a negative wind speed", base + ["--wind", "90,-1"], "--wind")
    refused("a wind above 40 m/s", base + ["--wind", "90,41"], "--wind")
    refused("gusts above 40 m/s", base + ["--gust", "41"], "--gust")
    refused("a current above 10 m/s", base + ["--current", "8,8"], "--current")
    refused("rows further apart than the run is long", base + ["--duration", "60", "--period", "120"], "--period")
    refused("a malformed --current", base + ["--current", "0.5"], "--current")
    refused("an unknown boat", ["sim", tree, "--boat", "canoe", "--start", "0,0,0", "-o", out("bad.csv")], "--boat")
    refused("a negative duration", base + ["--duration", "-5"], "--duration")
    refused("a period off the control grid", base + ["--period", "0.25"], "--period")
    refused("a negative gust", base + ["--gust", "-1"], "--gust")
    refused("a negative seed", base + ["--seed", "-1"], "--seed")
    refused("a seed beyond 64 bits", base + ["--seed", "18446744073709551616"], "--seed")
    refused("a seed that is no whole number", base + ["--seed", "1e3"], "--seed")
    refused("a hex start", base[:5] + ["0x10,0,0"] + base[6:], "--start")
    refused("a plot of another type", base + ["--plot", out("t.jpg")], "--plot")
    refused("an empty extent", base + ["--plot", out("t.png"), "--extent", "5,1,0,1"], "--extent")
    refused("a missing tree", ["sim", out("missing.yaml")] + base[2:], "cannot open")
    refused("an unwritable CSV", base[:-1] + [os.path.join(tmp, "no", "such", "dir.csv")], "-o", code=1)

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
