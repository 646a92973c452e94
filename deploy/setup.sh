#!/usr/bin/env bash
# Installs, idempotently, every Debian package vfleet needs to build, run and test, and the npm
# packages of services/view/web/ (d3, the live view's front-end library) and of tests/js/
# (independent readers the tests check recordings with, puppeteer-core to drive Debian's
# Chromium), exactly as their package-lock.json files pin them.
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
  iproute2 tcpdump procps systemd libssl-dev openssl libzstd-dev zlib1g-dev
  libcpp-httplib-dev chromium
)
# Node.js runs the test tools; a node and npm already on the PATH (another packaging of them)
# will do, else Debian's.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# The npm packages, installed again only when a lock file changed since the last install.
install_npm_tools() {
  local root dir
  root="$(cd "$(dirname "$0")/.." && pwd)"
  for dir in services/view/web tests/js; do
    if [[ -f "$root/$dir/node_modules/.package-lock.json" && "$root/$dir/node_modules/.package-lock.json" -nt "$root/$dir/package-lock.json" ]]; then
      echo "setup: npm packages of $dir already installed"
      continue
    fi
    echo "setup: installing the npm packages of $dir (package-lock.json)"
    (cd "$root/$dir" && npm ci --no-audit --no-fund --loglevel=error)
  done
}

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages already installed"
  install_npm_tools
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
install_npm_tools
echo "setup: done"
