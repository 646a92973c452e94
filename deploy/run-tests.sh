#!/usr/bin/env bash
# The test command (README, .ci/run): installs what is missing, builds both DDS variants (Fast DDS
# into build/, Cyclone DDS into build-cyclone/), runs the fuzzers for a bounded time, then
# every test of both builds (the Cyclone build: transport and integration tests; the
# middleware-free core is tested once, in build/). The Cyclone build's cross-vendor tests (transport interop, the
# mixed-vendor fleet) take their Fast DDS processes from build/. Exit status non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
bash deploy/build.sh
# The core's tests do not depend on the middleware: the Cyclone build leaves them to build/.
bash deploy/build.sh --cyclonedds -DVFLEET_INTEROP_BUILD="$PWD/build" -DVFLEET_BUILD_BENCHMARKS=OFF \
  -DVFLEET_BUILD_CORE_TESTS=OFF
# Every parser of untrusted input, for VFLEET_FUZZ_SECONDS each (AIS, MCAP, the YAML files).
bash deploy/fuzz.sh "${VFLEET_FUZZ_SECONDS:-15}"
# One build after the other: their integration tests use the same fixed DDS domain ids. Both
# run even when the first fails, so that one run reports every failure; the exit status is
# non-zero if either failed.
failed=()
echo "== tests of the Fast DDS build (build/)"
ctest --test-dir build --output-on-failure --timeout 600 -j 2 || failed+=("Fast DDS (build/)")
echo "== tests of the Cyclone DDS build (build-cyclone/), with the cross-vendor ones"
ctest --test-dir build-cyclone --output-on-failure --timeout 600 -j 2 || failed+=("Cyclone DDS (build-cyclone/)")
if ((${#failed[@]})); then
  printf '== tests FAILED in:'; printf ' [%s]' "${failed[@]}"; echo
  exit 1
fi
echo "== every test passed in both builds"
