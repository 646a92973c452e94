"""The benchmarks' fleet: N boats (half motorboats, half sailboats) on a ring of radius
max(60, 12 N) m, each crossing it through the centre with its contacts repelling, at a 10 Hz
control rate. Scenario text up to its `obstacles:` list; the callers add their obstacles."""
import math
import random


def ring_radius(boats):
    return max(60.0, 12.0 * boats)


def ring_fleet(name, boats, clock_mode, sim_s):
    radius = ring_radius(boats)
    lines = [f"name: {name}", "wind: {from_deg: 90, speed_mps: 3}",
             f"clock: {{mode: {clock_mode}, period_s: 0.1, duration_s: {sim_s}, step_timeout_s: 5}}", "boats:"]
    for i in range(boats):
        a = 2 * math.pi * i / boats + 0.1
        x, y = radius * math.cos(a), radius * math.sin(a)
        toward = math.degrees(a + math.pi)
        kind = "motorboat" if i % 2 == 0 else "sailboat"
        tree = (f"{{project_wind: {{of: {{add: [{{shift: {{x: {x:.3f}, y: {y:.3f}, of: {{rotate: {{deg: {toward:.3f}, "
                f"of: {{add: [attract_line, go_x]}}}}}}}}}}, {{repel_contacts: {{k: 50, range_m: 50}}}}]}}}}}}")
        lines.append(f"  - {{id: b{i}, kind: {kind}, start: {{x: {x:.3f}, y: {y:.3f}, heading_deg: {toward:.3f}}}, "
                     f"mission: {{name: cross, phases: [{{name: cross, field: {tree}}}]}}}}")
    return lines


def ring_obstacles(boats, obstacles, seed=2013):
    """`obstacles:` lines: moving obstacles spread over the ring's disc and beyond, each at its own
    speed (0.5-3 m/s) and course."""
    radius = ring_radius(boats)
    rng = random.Random(seed)
    lines = ["obstacles:"]
    for k in range(obstacles):
        r = radius * 1.3 * math.sqrt(rng.random())
        a = rng.uniform(0, 2 * math.pi)
        speed, course = rng.uniform(0.5, 3.0), rng.uniform(0, 2 * math.pi)
        lines.append(f"  - {{id: o{k}, radius_m: 2, start: [{r * math.cos(a):.2f}, {r * math.sin(a):.2f}], "
                     f"velocity: {{x_mps: {speed * math.cos(course):.3f}, y_mps: {speed * math.sin(course):.3f}}}}}")
    return lines


def run_figures(out):
    """What a run of the benchmark fleet cost, from its run folder: late steps, simulated time,
    CPU and peak memory of the boats (mean, max), physics, the broadcaster and the recorder (0
    where the process did not run), and the broadcaster's log."""
    import json
    import os
    import re
    summary = json.load(open(os.path.join(out, "summary.json")))
    log = open(os.path.join(out, "logs", "physics.log")).read()
    late = re.search(r"(\d+) late steps", log)
    collisions = re.search(r"(\d+) collisions", log)
    procs = summary["processes"]
    boats = [v for k, v in procs.items() if k.startswith("boat-")]
    ais_path = os.path.join(out, "logs", "ais.log")  # no broadcaster when there is nothing to broadcast
    return {
        "late": int(late.group(1)) if late else -1,
        "collisions": int(collisions.group(1)) if collisions else -1,
        "sim_s": summary["simulated_s"],
        "boat_cpu": sum(b["cpu_s"] for b in boats) / len(boats),
        "boat_cpu_max": max(b["cpu_s"] for b in boats),
        "boat_mb": sum(b["max_rss_kb"] for b in boats) / len(boats) / 1024,
        "physics_cpu": procs["physics"]["cpu_s"],
        "ais_cpu": procs.get("ais", {}).get("cpu_s", 0.0),
        "ais_mb": procs.get("ais", {}).get("max_rss_kb", 0) / 1024,
        "record_cpu": procs.get("record", {}).get("cpu_s", 0.0),
        "ais_log": open(ais_path).read() if os.path.exists(ais_path) else "",
    }


def print_comparison(rows, base, other, label_width, base_width):
    """(label, key) rows of two run_figures() results side by side, with the ratio other / base."""
    for label, key in rows:
        a, b = base[key], other[key]
        ratio = f"{b / a:5.2f}x" if isinstance(a, float) and a > 0 else ""
        print(f"  {label:<{label_width}} {a:>{base_width}.2f} {b:>14.2f} {ratio:>6}" if isinstance(a, float) else
              f"  {label:<{label_width}} {a:>{base_width}} {b:>14} {ratio:>6}")
