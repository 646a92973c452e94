#!/usr/bin/env bash
# Builds and runs every benchmark (not part of the test run); prints figures and ratios against
# baselines measured in the same run:
#   1. field evaluation: compiled trees vs a naive spec interpreter (same process);
#   2. control-loop latency through a real vfleet-boat vs a raw Fast DDS ping-pong, same QoS;
#   3. lock-step throughput of fleets of 1, 10 and 30 boats, CPU and memory per process;
#   4. a busy sea in real time: 50 boats among 500 obstacles (paged contact lists) against the
#      same fleet among 2, late steps and CPU per process;
#   5. DDS Security: time to a matched fleet, lock-step throughput and CPU, secure vs plain.
#   6.-7. recording and the live view (below);
#   8. avoidance: the randomized encounter suite, reactive vs predictive on the same encounters;
#   9. cost as the work grows: 1 to 100 boats among 0 to 1000 contacts, both builds, per step.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
bash deploy/build.sh
mkdir -p out/bench

echo "== 1. field evaluation =="
build/tests/bench/vfleet-bench-field --benchmark_min_time="${VFLEET_BENCH_MIN_TIME:-0.5}"

echo
echo "== 2. control-loop latency (20000 round trips each) =="
build/tests/bench/vfleet-bench-ddsping --rounds 20000 --domain 190 | tee out/bench/ddsping.txt
build/tests/bench/vfleet-bench-ddsping --rounds 20000 --domain 191 --pong-thread | tee out/bench/ddsping-thread.txt
build/tests/bench/vfleet-bench-loop --boat build/bin/vfleet-boat --round-trips 20000 --domain 192 2>/dev/null | tee out/bench/loop.txt
python3 - <<'PY'
import re
def pct(path):
    m = re.search(r"p50 ([0-9.]+) +p90 ([0-9.]+) +p99 ([0-9.]+)", open(path).read())
    return float(m.group(1)), float(m.group(3))
raw, thread, loop = pct("out/bench/ddsping.txt"), pct("out/bench/ddsping-thread.txt"), pct("out/bench/loop.txt")
print(f"\n  {'path':<46} {'p50 us':>8} {'p99 us':>8}")
print(f"  {'raw Fast DDS ping-pong (pong in its listener)':<46} {raw[0]:>8.1f} {raw[1]:>8.1f}")
print(f"  {'raw Fast DDS ping-pong (pong in its main loop)':<46} {thread[0]:>8.1f} {thread[1]:>8.1f}")
print(f"  {'physics -> vfleet-boat -> physics':<46} {loop[0]:>8.1f} {loop[1]:>8.1f}")
print(f"  control loop / raw (listener): p50 {loop[0]/raw[0]:.2f}x, p99 {loop[1]/raw[1]:.2f}x;"
      f" / raw (main loop): p50 {loop[0]/thread[0]:.2f}x  (target p50 <= 1.5x, p99 <= 1000 us)")
PY

echo
bins=(build/bin)
[[ -x build-cyclone/bin/vfleet-launch ]] && bins+=(build-cyclone/bin)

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
echo "== 9. cost as the work grows (lock-step, 1 to 100 boats among 0 to 1000 contacts; per step, start-up excluded) =="
python3 tests/bench/growth.py out/bench/growth "${VFLEET_BENCH_GROWTH_S:-30}" "${VFLEET_BENCH_GROWTH_BOATS:-1,10,30,50,100}" \
  "${VFLEET_BENCH_GROWTH_CONTACTS:-0,100,1000}" "${bins[@]}"
