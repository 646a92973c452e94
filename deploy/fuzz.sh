#!/usr/bin/env bash
# Fuzzes vfleet's parsers of untrusted input with libFuzzer (tests/fuzz/), each for a bounded time:
#   ais   the AIS decoder, an NMEA feed through the whole pipeline (fuzz_ais_decoder)
#   mcap  the MCAP reader every recording is read with (fuzz_mcap_reader)
#   yaml  the scenario, mission file and field tree readers (fuzz_yaml_inputs)
#   mission  a mission as the wire may bring one, through its checks and the controller
#            (fuzz_mission_spec)
# Usage: deploy/fuzz.sh [SECONDS] [TARGET...]   (SECONDS per target, default 15; every target)
#
# Configures build-fuzz/ with clang++ and -DVFLEET_BUILD_FUZZERS=ON, builds the fuzz targets asked
# for, seeds each one's corpus in build-fuzz/corpus-TARGET/ from the repository (the real AIS
# sample, one file per line and runs of 8 lines; small recordings of vfleet's own MCAP writer; the
# shipped scenarios, missions and trees; for missions, bytes the target builds a mission from), and
# runs. Exit status: 0 no crash, 1 a crash, leak or
# timeout (the reproducer is in build-fuzz/artifacts-TARGET/) or a failed build, 2 bad usage.
set -euo pipefail

usage() {
  echo "usage: deploy/fuzz.sh [SECONDS] [ais|mcap|yaml|mission ...]  (SECONDS per target, a positive whole number, default 15)" >&2
  exit 2
}
seconds=15
if [[ $# -gt 0 && "$1" =~ ^[0-9]+$ ]]; then
  seconds="$1"
  shift
fi
[[ "$seconds" -gt 0 ]] || usage
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(ais mcap yaml mission)
for t in "${targets[@]}"; do
  case "$t" in ais | mcap | yaml | mission) ;; *) usage ;; esac
done

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
jobs="${VFLEET_JOBS:-2}"

if ! command -v clang++ > /dev/null; then
  echo "fuzz: clang++ not found (Debian packages clang and libclang-rt-14-dev)" >&2
  exit 1
fi

binary_of() {
  case "$1" in
    ais) echo fuzz_ais_decoder ;; mcap) echo fuzz_mcap_reader ;; yaml) echo fuzz_yaml_inputs ;;
    mission) echo fuzz_mission_spec ;;
  esac
}

echo "fuzz: configuring $build"
CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVFLEET_BUILD_FUZZERS=ON -DVFLEET_BUILD_TESTS=ON -DVFLEET_BUILD_BENCHMARKS=OFF \
  > "$build.configure.log" 2>&1 || { cat "$build.configure.log" >&2; exit 1; }
rm -f "$build.configure.log"
binaries=()
for t in "${targets[@]}"; do
  b="$(binary_of "$t")"
  if ! grep -q "$b" "$build/build.ninja"; then
    echo "fuzz: no $b target: tests/CMakeLists.txt must add_subdirectory(fuzz)" >&2
    exit 1
  fi
  binaries+=("$b")
done
echo "fuzz: building ${binaries[*]}"
cmake --build "$build" --target "${binaries[@]}" -j "$jobs"

# Seeds, from what the repository holds: a missing source is a broken checkout.
require_file() {
  if [[ ! -e "$1" ]]; then
    echo "fuzz: $1 not found: the seeds come from it (a broken checkout?)" >&2
    exit 1
  fi
}
seed_ais() {
  local corpus="$1" sample="$root/tests/data/ais/real-sample.nmea" n=0 chunk=() line
  require_file "$sample"
  while IFS= read -r line || [[ -n "$line" ]]; do
    n=$((n + 1))
    printf '%s\n' "$line" > "$corpus/sample-line-$n"
    chunk+=("$line")
    if ((${#chunk[@]} == 8)); then
      printf '%s\n' "${chunk[@]}" > "$corpus/sample-run-$n"
      chunk=()
    fi
  done < "$sample"
  echo "fuzz: ais corpus seeded from $sample ($n lines)"
}
seed_mcap() {
  VFLEET_FUZZ_WRITE_SEEDS="$1" "$build/tests/fuzz/fuzz_mcap_reader"
  echo "fuzz: mcap corpus seeded with recordings of vfleet's writer (zstd, uncompressed, one cut short)"
}
seed_mission() {
  # The target reads a mission out of any bytes: two seeds of different shapes are enough.
  head -c 512 /dev/zero > "$1/zeros"
  printf '%0512d' 7 | tr 0 '\377' > "$1/ones"
  echo "fuzz: mission corpus seeded"
}
seed_yaml() {
  local corpus="$1" n=0 f
  for dir in deploy/scenarios deploy/missions deploy/examples/fields tests/integration/scenarios tests/integration/missions; do
    require_file "$root/$dir"
    for f in "$root/$dir"/*.yaml; do
      n=$((n + 1))
      cp "$f" "$corpus/$(basename "$dir")-$(basename "$f")"
    done
  done
  echo "fuzz: yaml corpus seeded with $n scenarios, missions and trees"
}

for t in "${targets[@]}"; do
  b="$(binary_of "$t")"
  corpus="$build/corpus-$t"
  artifacts="$build/artifacts-$t"
  mkdir -p "$corpus" "$artifacts"
  "seed_$t" "$corpus"
  extra=()
  case "$t" in
    ais) extra=(-max_len=4096 -dict="$root/tests/fuzz/ais.dict") ;;
    mcap) extra=(-max_len=8192) ;;
    yaml) extra=(-max_len=8192 -dict="$root/tests/fuzz/yaml.dict") ;;
    mission) extra=(-max_len=2048) ;;
  esac
  # libFuzzer's progress (thousands of lines) goes to a log; the console gets its final stats, or
  # the log's end on a failure.
  log="$build/fuzz-$t.log"
  echo "fuzz: $t: running $b for ${seconds} s (libFuzzer's output: $log)"
  if ! "$build/tests/fuzz/$b" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -error_exitcode=1 \
    -timeout_exitcode=1 -print_final_stats=1 "${extra[@]}" -artifact_prefix="$artifacts/" "$corpus" > "$log" 2>&1; then
    tail -n 80 "$log" >&2
    echo "fuzz: $t: FAILED (reproducer in $artifacts/)" >&2
    exit 1
  fi
  grep -E '^stat::(number_of_executed_units|peak_rss_mb|new_units_added)' "$log" | sed "s/^/fuzz: $t: /"
  echo "fuzz: $t: no crash in ${seconds} s"
done
