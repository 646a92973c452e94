#!/usr/bin/env bash
# Configures and builds vfleet into build/ (executables in build/bin/). Extra arguments go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja "$@" > build.configure.log 2>&1 || { cat build.configure.log >&2; exit 1; }
rm -f build.configure.log
cmake --build build -j "$(nproc)"
