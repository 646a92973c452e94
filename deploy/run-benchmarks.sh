#!/usr/bin/env bash
# Builds and runs every benchmark in tests/bench/ (not part of the test run); prints figures and
# ratios against the baselines measured in the same process.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
bash deploy/build.sh
echo "== field evaluation =="
build/tests/bench/vfleet-bench-field --benchmark_min_time="${VFLEET_BENCH_MIN_TIME:-0.5}"
