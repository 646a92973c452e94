#!/usr/bin/env bash
# The test command (README, .ci/run): installs what is missing, builds, runs the decoder fuzzer for
# a bounded time, then every test registered with ctest. Exit status non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
bash deploy/build.sh
if [[ -x deploy/fuzz-ais.sh ]]; then
  bash deploy/fuzz-ais.sh "${VFLEET_FUZZ_SECONDS:-60}"
fi
ctest --test-dir build --output-on-failure --timeout 600 -j 2
