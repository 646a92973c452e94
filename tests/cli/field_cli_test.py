#!/usr/bin/env python3
"""The vfleet-field command line as a user meets it: exit codes, messages, outputs.

Usage: field_cli_test.py VFLEET_FIELD EXAMPLES_DIR
"""
import os
import re
import subprocess
import sys
import tempfile

binary, examples = sys.argv[1], sys.argv[2]
passed = failed = 0


def run(args, stdin=""):
    return subprocess.run([binary] + args, input=stdin, capture_output=True, text=True, timeout=60)


def check(name, condition, detail=""):
    global passed, failed
    if condition:
        passed += 1
    else:
        failed += 1
        print(f"FAIL {name}: {detail}")


with tempfile.TemporaryDirectory() as tmp:
    def tree(text):
        path = os.path.join(tmp, f"t{passed + failed}.yaml")
        with open(path, "w") as f:
            f.write(text)
        return path

    r = run(["--help"])
    check("--help exits 0 and lists the subcommands", r.returncode == 0 and all(w in r.stdout for w in ("eval", "check", "plot")), r.stdout)
    r = run([])
    check("no subcommand is bad usage", r.returncode == 2, r.returncode)
    r = run(["frobnicate"])
    check("an unknown subcommand is bad usage", r.returncode == 2, r.returncode)

    good = tree("add: [go_x, {rotate: {deg: 90, of: go_x}}]\n")
    r = run(["check", good])
    check("check prints the canonical form", r.returncode == 0 and r.stdout == "add:\n  - go_x\n  - rotate:\n      deg: 90\n      of: go_x\n", repr(r.stdout))

    bad = tree("add:\n  - go_x\n  - {rotate: {deg: 30, of: repel_pont}}\n")
    r = run(["check", bad])
    check("check exits 2 on a malformed tree", r.returncode == 2, r.returncode)
    check("and names the node path and the problem", "add[1].rotate.of: unknown field 'repel_pont'" in r.stderr, r.stderr)
    check("and the line", "(line 3)" in r.stderr, r.stderr)
    check("and prints nothing on stdout", r.stdout == "", r.stdout)

    r = run(["check", os.path.join(tmp, "missing.yaml")])
    check("a missing file is invalid input", r.returncode == 2 and "cannot open" in r.stderr, r.stderr)

    r = run(["eval", good], "1 2\n\n-3.5 4e1\n")
    check("eval prints one line per point, %.17g", r.returncode == 0 and r.stdout.splitlines() == ["10 10", "10 10"], repr(r.stdout))
    r = run(["eval", tree("{shift: {x: 1, of: repel_point}}")], "3 0\n")
    check("eval's numbers are exact", r.stdout.strip() == "0.5 0", r.stdout)
    overflowing = tree("{gain: {g: 1e300, of: {gain: {g: 1e300, of: go_x}}}}\n")
    r = run(["eval", overflowing], "1 2\n3 4\n")
    check("a field that overflows doubles: every line printed, each said on stderr, exit 1",
          r.returncode == 1 and r.stdout.splitlines() == ["inf 0", "inf 0"] and
          r.stderr.count("is not finite (inf 0)") == 2 and "stdin line 2: the field at (3 4)" in r.stderr,
          (r.returncode, r.stdout, r.stderr))
    r = run(["eval", tree("{shift: {x: 1e308, of: circular}}\n")], "0 0\n-1e308 0\n")
    check("... only where it overflows: the first point is finite, the second not",
          r.returncode == 1 and r.stdout.splitlines()[0] == "0 1e+308" and "stdin line 1" not in r.stderr and
          "stdin line 2" in r.stderr, (r.returncode, r.stdout, r.stderr))
    with tempfile.TemporaryDirectory() as sim_dir:
        r = run(["sim", overflowing, "--boat", "motorboat", "--start", "0,0,0", "--duration", "5",
                 "-o", os.path.join(sim_dir, "track.csv")])
        check("sim of a field that overflows: warns with the time and place",
              r.returncode == 0 and "warning: the field is not finite at t = 0 s, (0.0, 0.0) m" in r.stderr, r.stderr)
    r = run(["eval", good], "1 2\n1 two\n3 4\n")
    check("eval stops at a malformed point with exit 2", r.returncode == 2, r.returncode)
    check("naming its line", "stdin line 2" in r.stderr, r.stderr)
    check("after the points before it", r.stdout.splitlines() == ["10 10"], r.stdout)
    r = run(["eval", good], "1 2 3\n")
    check("three numbers on a line are refused", r.returncode == 2, r.returncode)
    r = run(["eval", good], "nan 2\n")
    check("non-finite points are refused", r.returncode == 2, r.returncode)
    r = run(["eval", bad], "1 2\n")
    check("eval of a malformed tree exits 2 with nothing on stdout", r.returncode == 2 and r.stdout == "", r.stdout)

    png = os.path.join(tmp, "f.png")
    r = run(["plot", os.path.join(examples, "circle-following.yaml"), "-o", png, "--extent", "-100,100,-100,100",
             "--grid", "15", "--stream", "5,0"])
    check("plot writes a PNG", r.returncode == 0 and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", r.stderr)
    svg = os.path.join(tmp, "f.svg")
    r = run(["plot", good, "-o", svg])
    check("plot writes an SVG", r.returncode == 0 and b"<svg" in open(svg, "rb").read(400), r.stderr)
    # A title that is not UTF-8 (a file name of another encoding) is drawn with replacement marks,
    # and the plot is drawn whole: cairo draws nothing more after text that is not UTF-8.
    strokes = []
    for title in ("plain", "bad \udcff\udcfe title", "\u00e9" * 3000):
        r = run(["plot", good, "-o", svg, "--title", title])
        strokes.append(open(svg, "rb").read().count(b"stroke-width") if r.returncode == 0 else -1)
    check("a title that is not UTF-8, or too long to fit, leaves the rest of the plot whole",
          strokes[0] > 100 and strokes[1] == strokes[0] and strokes[2] == strokes[0], strokes)
    r = run(["plot", overflowing, "-o", svg])
    check("a plot of a field that overflows doubles says so, exit 1 (its dots are not a vanishing field)",
          r.returncode == 1 and "the field is not finite at 625 of the points evaluated, the first (-9.6, -9.6)" in r.stderr,
          (r.returncode, r.stderr))
    # A field of one magnitude everywhere but for rounding (scale caps it at 1e9 m/s): one arrow
    # colour, where colouring by the rounding's noise gave several.
    r = run(["plot", tree("{scale: {k: 1e300, of: repel_point}}\n"), "-o", svg])
    colours = set(re.findall(r"stroke:rgb\([^)]*\)", open(svg).read()))
    check("a field of one magnitude is drawn in one colour (and the axes')", r.returncode == 0 and len(colours) <= 2,
          (r.returncode, sorted(colours)))
    r = run(["plot", good, "-o", os.path.join(tmp, "f.jpg")])
    check("plot refuses other file types", r.returncode == 2 and ".png or .svg" in r.stderr, r.stderr)
    r = run(["plot", good, "-o", png, "--extent", "5,1,0,1"])
    check("plot refuses an empty extent", r.returncode == 2, r.stderr)
    r = run(["plot", good, "-o", png, "--stream", "1;2"])
    check("plot refuses a malformed stream start", r.returncode == 2 and "--stream" in r.stderr, r.stderr)

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
