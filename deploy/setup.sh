#!/usr/bin/env bash
# Installs, idempotently, every Debian package vfleet needs to build, run and test.
# Usage: deploy/setup.sh   (as root on Debian 12; the only network access vfleet ever needs)
# Both DDS backends' packages are installed: the test command builds and tests both.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git python3
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  cyclonedds-dev cyclonedds-tools libtinyxml2-dev
  libeigen3-dev catch2 libyaml-cpp-dev libgeographiclib-dev libcli11-dev nlohmann-json3-dev
  libbenchmark-dev libcairo2-dev fonts-dejavu-core
  gpsd-clients clang libclang-rt-14-dev
  iproute2 tcpdump procps systemd libssl-dev openssl
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
  echo "setup: missing packages: ${missing[*]}" >&2
  echo "setup: run as root (or install them yourself) and try again" >&2
  exit 1
fi

echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
