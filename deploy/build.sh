#!/usr/bin/env bash
# Configures and builds vfleet (executables in <folder>/bin/). Extra arguments go to cmake.
#   deploy/build.sh [CMAKE_ARGS...]               Fast DDS, into build/
#   deploy/build.sh --cyclonedds [CMAKE_ARGS...]  Cyclone DDS, into build-cyclone/
set -euo pipefail
cd "$(dirname "$0")/.."
folder=build
if [[ "${1:-}" == "--cyclonedds" ]]; then
  shift
  folder=build-cyclone
  set -- -DVFLEET_DDS=cyclonedds "$@"
fi
cmake -S . -B "$folder" -G Ninja "$@" > "$folder.configure.log" 2>&1 || { cat "$folder.configure.log" >&2; exit 1; }
rm -f "$folder.configure.log"
cmake --build "$folder" -j "$(nproc)"
