#!/usr/bin/env python3
"""Checks `vfleet-field eval` against an independent reading of the paper's equations.

The reference below is written from docs/conventions.md and the paper alone, in Python, with
none of the C++ code's structure: random trees of depth <= 4 are generated as JSON (which the
tree format accepts), evaluated here and by the binary at random points, and compared to 1e-9
relative. Usage: field_eval_reference.py VFLEET_FIELD [TREES] [SEED]
"""
import json
import math
import random
import subprocess
import sys
import tempfile


def atom(name, params, x, y):
    r2 = x * x + y * y
    r = math.sqrt(r2)
    if name == "attract_circle":
        s = math.atan(params["rho"] * (params["r0"] - r))
        return x * s, y * s
    if name == "circular":
        return y, -x
    if name == "attract_line":
        return 0.0, (1.0 / y) * (10.0 * y * math.atan(-y / 50.0)) if y != 0 else 0.0
    if name == "go_x":
        return 10.0, 0.0
    if name == "attract_point_long":
        return (0.0, 0.0) if r == 0 else (-x / r * math.exp(-1 / r), -y / r * math.exp(-1 / r))
    if name == "attract_point_short":
        return -x / r2, -y / r2
    if name == "repel_point":
        return x / r2, y / r2
    if name == "repel_line":
        return 0.0, 1.0 / y
    raise ValueError(name)


def evaluate(node, x, y):
    if isinstance(node, str):
        return atom(node, {}, x, y)
    (kind, body), = node.items()
    if kind == "add":
        total = (0.0, 0.0)
        for child in body:
            v = evaluate(child, x, y)
            total = (total[0] + v[0], total[1] + v[1])
        return total
    if kind in ("attract_circle",):
        return atom(kind, body, x, y)
    child = body["of"]
    if kind == "rotate":
        a = math.radians(body["deg"])
        c, s = math.cos(a), math.sin(a)
        vx, vy = evaluate(child, c * x + s * y, -s * x + c * y)
        return c * vx - s * vy, s * vx + c * vy
    if kind == "scale":
        return evaluate(child, x / body["k"], y / body["k"])
    if kind == "gain":
        vx, vy = evaluate(child, x, y)
        return body["g"] * vx, body["g"] * vy
    if kind == "shift":
        return evaluate(child, x - body.get("x", 0.0), y - body.get("y", 0.0))
    if kind == "project":
        vx, vy = evaluate(child, x, y)
        n = math.hypot(vx, vy)
        w = math.radians(body["wind_from_deg"])
        h = math.radians(body.get("half_angle_deg", 45.0))
        if n == 0:
            return vx, vy
        off = math.acos(max(-1.0, min(1.0, (vx * math.cos(w) + vy * math.sin(w)) / n)))
        if off >= h:
            return vx, vy
        best = None
        for edge in (w + h, w - h):
            ex, ey = math.cos(edge), math.sin(edge)
            d = vx * ex + vy * ey
            if best is None or d > best[0]:
                best = (d, ex, ey)
        d, ex, ey = best
        return d * ex, d * ey
    raise ValueError(kind)


def random_tree(rng, depth):
    atoms = ["circular", "attract_line", "go_x", "attract_point_long", "attract_point_short",
             "repel_point", "repel_line"]
    if depth <= 1 or rng.random() < 0.3:
        if rng.random() < 0.15:
            return {"attract_circle": {"rho": rng.uniform(0.05, 1), "r0": rng.uniform(0.5, 30)}}
        return rng.choice(atoms)
    op = rng.choice(["add", "rotate", "scale", "gain", "shift", "project"])
    if op == "add":
        return {"add": [random_tree(rng, depth - 1) for _ in range(rng.randint(2, 3))]}
    child = random_tree(rng, depth - 1)
    params = {
        "rotate": lambda: {"deg": rng.uniform(-360, 360)},
        "scale": lambda: {"k": rng.uniform(0.1, 50)},
        "gain": lambda: {"g": rng.uniform(-5, 5)},
        "shift": lambda: {"x": rng.uniform(-40, 40), "y": rng.uniform(-40, 40)},
        "project": lambda: {"wind_from_deg": rng.uniform(-180, 180), "half_angle_deg": rng.uniform(15, 80)},
    }[op]()
    params["of"] = child
    return {op: params}


def close(a, b, rel=1e-9):
    return abs(a - b) <= rel * max(1.0, abs(b))


def main():
    binary = sys.argv[1]
    trees = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 20261213
    rng = random.Random(seed)
    compared = failed = skipped = 0
    with tempfile.TemporaryDirectory() as tmp:
        for t in range(trees):
            tree = random_tree(rng, 4)
            path = f"{tmp}/tree{t}.json"
            with open(path, "w") as f:
                json.dump(tree, f)
            points = [(rng.uniform(-60, 60), rng.uniform(-60, 60)) for _ in range(25)]
            run = subprocess.run([binary, "eval", path], input="".join(f"{x!r} {y!r}\n" for x, y in points),
                                 capture_output=True, text=True, timeout=60)
            if run.returncode != 0:
                print(f"FAIL tree {t}: exit {run.returncode}: {run.stderr}\n{json.dumps(tree)}")
                failed += 1
                continue
            lines = run.stdout.splitlines()
            if len(lines) != len(points):
                print(f"FAIL tree {t}: {len(lines)} output lines for {len(points)} points")
                failed += 1
                continue
            for (x, y), line in zip(points, lines):
                try:
                    want = evaluate(tree, x, y)
                except (ZeroDivisionError, ValueError):
                    skipped += 1  # exactly singular: the reference has no value to compare
                    continue
                got = tuple(float(v) for v in line.split())
                compared += 1
                if not (close(got[0], want[0]) and close(got[1], want[1])):
                    failed += 1
                    print(f"FAIL tree {t} at ({x!r}, {y!r}): got {got}, reference {want}\n  {json.dumps(tree)}")
    print(f"{compared} points on {trees} random trees compared to 1e-9 relative, {skipped} singular skipped")
    print(f"{compared - failed} passed, {failed} failed")
    return 1 if failed or compared == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
