#!/usr/bin/env bash
# Fuzzes the AIS decoder (tests/fuzz/fuzz_ais_decoder.cpp) with libFuzzer for a bounded time.
# Usage: deploy/fuzz-ais.sh [SECONDS]   (default 60)
#
# Configures build-fuzz/ with clang++ and -DVFLEET_BUILD_FUZZERS=ON, builds only the fuzz target,
# seeds a corpus in build-fuzz/corpus-ais/ from the repository's real AIS sample,
# tests/data/ais/real-sample.nmea (one file per line, and runs of 8 lines so that multi-sentence
# messages are in it too), and runs. Exit status: 0 no crash, 1 a crash, leak or timeout (the
# reproducer is in build-fuzz/artifacts-ais/) or a failed build, 2 bad usage.
set -euo pipefail

seconds="${1:-60}"
if [[ $# -gt 1 || ! "$seconds" =~ ^[0-9]+$ || "$seconds" -eq 0 ]]; then
  echo "usage: deploy/fuzz-ais.sh [SECONDS]  (a positive whole number, default 60)" >&2
  exit 2
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
sample="$root/tests/data/ais/real-sample.nmea"
corpus="$build/corpus-ais"
artifacts="$build/artifacts-ais"
jobs="${VFLEET_JOBS:-2}"

if ! command -v clang++ > /dev/null; then
  echo "fuzz-ais: clang++ not found (Debian packages clang and libclang-rt-14-dev)" >&2
  exit 1
fi

echo "fuzz-ais: configuring $build"
CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVFLEET_BUILD_FUZZERS=ON -DVFLEET_BUILD_TESTS=ON -DVFLEET_BUILD_BENCHMARKS=OFF \
  > "$build.configure.log" 2>&1 || { cat "$build.configure.log" >&2; exit 1; }
rm -f "$build.configure.log"
if ! grep -q "fuzz_ais_decoder" "$build/build.ninja"; then
  echo "fuzz-ais: no fuzz_ais_decoder target: tests/CMakeLists.txt must add_subdirectory(fuzz)" >&2
  exit 1
fi
echo "fuzz-ais: building fuzz_ais_decoder"
cmake --build "$build" --target fuzz_ais_decoder -j "$jobs"

mkdir -p "$corpus" "$artifacts"
if [[ ! -f "$sample" ]]; then
  echo "fuzz-ais: $sample not found: the seeds come from it (a broken checkout?)" >&2
  exit 1
fi
n=0
chunk=()
while IFS= read -r line || [[ -n "$line" ]]; do
  n=$((n + 1))
  printf '%s\n' "$line" > "$corpus/sample-line-$n"
  chunk+=("$line")
  if ((${#chunk[@]} == 8)); then
    printf '%s\n' "${chunk[@]}" > "$corpus/sample-run-$n"
    chunk=()
  fi
done < "$sample"
echo "fuzz-ais: corpus seeded from $sample ($n lines)"

# libFuzzer's progress (thousands of lines) goes to a log; the console gets its final stats, or
# the log's end on a failure.
log="$build/fuzz-ais.log"
echo "fuzz-ais: running for ${seconds} s (libFuzzer's output: $log)"
if ! "$build/tests/fuzz/fuzz_ais_decoder" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
  -rss_limit_mb=2048 -error_exitcode=1 -timeout_exitcode=1 -print_final_stats=1 \
  -dict="$root/tests/fuzz/ais.dict" -artifact_prefix="$artifacts/" "$corpus" > "$log" 2>&1; then
  tail -n 80 "$log" >&2
  echo "fuzz-ais: FAILED (reproducer in $artifacts/)" >&2
  exit 1
fi
grep -E '^stat::(number_of_executed_units|peak_rss_mb|new_units_added)' "$log" | sed 's/^/fuzz-ais: /'
echo "fuzz-ais: no crash in ${seconds} s"
