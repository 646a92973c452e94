#!/usr/bin/env bash
# Builds and runs every benchmark (not part of the test run); prints figures and ratios against
# baselines measured in the same run:
#   1. field evaluation: compiled trees vs a naive spec interpreter (same process);
#   2. control-loop latency through a real vfleet-boat vs the vendor's raw ping-pong, same QoS, every build;
#   3. lock-step throughput of fleets of 1, 10 and 30 boats, CPU and memory per process;
#   4. a busy sea in real time: 50 boats among 500 obstacles (paged contact lists) against the
#      same fleet among 2, late steps and CPU per process;
#   5. DDS Security: time to a matched fleet, lock-step throughput and CPU, secure vs plain.
#   6.-7. recording and the live view (below);
#   8. avoidance: the randomized encounter suite, reactive vs predictive on the same encounters;
#   9. cost as the work grows: 1 to 100 boats among 0 to 1000 contacts, both builds, per step;
#  10. a thousand AIS targets: 50 boats in real time among 1000 vessels heard over UDP, both builds;
#  11. discovery on a LAN of two network namespaces, 10 and 50 participants: Fast DDS simple vs its
#      discovery server, Cyclone unicast peers vs fixed peers (needs root and ip netns).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
bash deploy/build.sh
bash deploy/build.sh --cyclonedds  # every comparison between the vendors runs in this one run
mkdir -p out/bench

echo "== 1. field evaluation =="
build/tests/bench/vfleet-bench-field --benchmark_min_time="${VFLEET_BENCH_MIN_TIME:-0.5}"

echo
bins=(build/bin build-cyclone/bin)

echo "== 2. control-loop latency (20000 round trips each), every build: a real vfleet-boat vs the vendor's raw ping-pong =="
domain=190
for bin in "${bins[@]}"; do
  build=$(dirname "$bin")
  tag=$(basename "$build")
  echo "-- $build"
  "$build/tests/bench/vfleet-bench-ddsping" --rounds 20000 --domain $domain | tee "out/bench/ddsping-$tag.txt"
  "$build/tests/bench/vfleet-bench-ddsping" --rounds 20000 --domain $((domain + 1)) --pong-thread | tee "out/bench/ddsping-thread-$tag.txt"
  "$build/tests/bench/vfleet-bench-loop" --boat "$bin/vfleet-boat" --round-trips 20000 --domain $((domain + 2)) 2>/dev/null | tee "out/bench/loop-$tag.txt"
  domain=$((domain + 3))
done
python3 - "${bins[@]}" <<'PY'
import os, re, sys
def pct(path):
    text = open(path).read()
    m = re.search(r"p50 ([0-9.]+) +p90 ([0-9.]+) +p99 ([0-9.]+)", text)
    return float(m.group(1)), float(m.group(3))
print(f"\n  {'build':<16} {'path':<44} {'p50 us':>8} {'p99 us':>8}")
for bin_dir in sys.argv[1:]:
    tag = os.path.basename(os.path.dirname(bin_dir))
    vendor = re.search(r"raw (.+?) round trip", open(f"out/bench/ddsping-{tag}.txt").read()).group(1)
    raw, thread, loop = (pct(f"out/bench/{name}-{tag}.txt") for name in ("ddsping", "ddsping-thread", "loop"))
    for label, (p50, p99) in ((f"raw {vendor}, pong in its listener", raw), (f"raw {vendor}, pong in its main loop", thread),
                              ("physics -> vfleet-boat -> physics", loop)):
        print(f"  {tag:<16} {label:<44} {p50:>8.1f} {p99:>8.1f}")
    print(f"  {tag:<16} control loop / raw (listener): p50 {loop[0]/raw[0]:.2f}x, p99 {loop[1]/raw[1]:.2f}x;"
          f" / raw (main loop): p50 {loop[0]/thread[0]:.2f}x  (target p50 <= 1.5x, p99 <= 1000 us)")
PY

echo
echo "== 3. lock-step fleet throughput (without recording: step 6 measures the recorder), every build =="
for bin in "${bins[@]}"; do
  echo "-- $bin"
  python3 tests/bench/fleet_throughput.py "$bin" "out/bench/throughput-$(basename "$(dirname "$bin")")" "${VFLEET_BENCH_SIM_S:-120}" 1 10 30
done

echo
echo "== 4. a busy sea in real time (50 boats, 500 obstacles vs 2) =="
python3 tests/bench/busy_sea.py build/bin out/bench/busy-sea "${VFLEET_BENCH_BUSY_S:-60}" 50 500

echo
echo "== 5. what DDS Security costs (plain vs secure, both builds when the Cyclone build exists) =="
python3 tests/bench/security_cost.py out/bench/security "${VFLEET_BENCH_SIM_S:-120}" "${bins[@]}"

echo
echo "== 6. what recording costs (run.mcap vs --no-record, 10 boats; both builds when the Cyclone build exists) =="
python3 tests/bench/record_cost.py out/bench/record "${VFLEET_BENCH_SIM_S:-120}" "${VFLEET_BENCH_ROUNDS:-3}" "${bins[@]}"

echo
echo "== 7. what the live view costs (50 boats, 500 obstacles, a headless Chromium page; live and replayed) =="
python3 tests/bench/view_cost.py build/bin . out/bench/view "${VFLEET_BENCH_VIEW_S:-90}" 50 500

echo
echo "== 8. avoidance: 1000 randomized encounters, the paper's reactive field vs the predictive one (in-process fleet) =="
build/tests/bench/vfleet-bench-encounters --encounters "${VFLEET_BENCH_ENCOUNTERS:-1000}" --out out/bench/encounters

echo
echo "== 9. cost as the work grows (lock-step, 1 to 100 boats among 0 to 1000 contacts, and 1000 with a 60 m contact range; per step, start-up excluded) =="
python3 tests/bench/growth.py out/bench/growth "${VFLEET_BENCH_GROWTH_S:-30}" "${VFLEET_BENCH_GROWTH_BOATS:-1,10,30,50,100}" \
  "${VFLEET_BENCH_GROWTH_CONTACTS:-0,100,1000,1000@60}" "${bins[@]}"

echo
echo "== 10. a thousand AIS targets in real time (50 boats, 1000 vessels from a real-rate NMEA feed over UDP; then within a 500 m contact range), every build =="
for bin in "${bins[@]}"; do
  echo "-- $bin"
  python3 tests/bench/ais_sea.py "$bin" "out/bench/ais-sea-$(basename "$(dirname "$bin")")" "${VFLEET_BENCH_BUSY_S:-60}" 50 1000
done

echo
echo "== 11. discovery on a LAN (two network namespaces, 10 and 50 participants): simple vs discovery server (Fast DDS), peers vs fixed peers (Cyclone) =="
python3 tests/bench/lan_discovery.py out/bench/lan-discovery "${bins[@]}"
