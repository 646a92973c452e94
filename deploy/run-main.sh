#!/usr/bin/env bash
# The main job (README): installs what is missing, builds, runs the fleet demo (four boats and two
# moving obstacles, each service its own process, over DDS on loopback) into out/fleet-demo/,
# and renders the paper's field figures into out/figures/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
bash deploy/build.sh

echo
echo "== the paper's field figures =="
out=out/figures
mkdir -p "$out"
for tree in deploy/examples/fields/*.yaml; do
  name=$(basename "$tree" .yaml)
  # Each example names its plot extent and streamline starts in a "# plot:" comment.
  read -r -a args <<< "$(sed -n 's/^# plot: //p' "$tree")"
  build/bin/vfleet-field plot "$tree" -o "$out/$name.png" "${args[@]}"
done
echo "$(ls "$out"/*.png | wc -l) figures in $out/"

echo
echo "== the fleet demo: deploy/scenarios/fleet-demo.yaml =="
status=0
build/bin/vfleet-launch deploy/scenarios/fleet-demo.yaml --out out/fleet-demo || status=$?
echo
echo "Look at: out/fleet-demo/tracks.png (the run), out/fleet-demo/summary.json (the checks), out/figures/*.png"
echo "Watch it again in a browser: build/bin/vfleet-view out/fleet-demo  (then open http://127.0.0.1:8080/)"
echo "Watch a run live: build/bin/vfleet-launch deploy/scenarios/fleet-demo.yaml --clock scaled:2 --view"
exit "$status"
