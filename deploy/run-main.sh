#!/usr/bin/env bash
# The main job (README): installs what is missing, builds, and renders the paper's field figures
# (Fig. 1 a-f, Fig. 2) and its compositions into out/figures/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
bash deploy/build.sh
out=out/figures
mkdir -p "$out"
for tree in deploy/examples/fields/*.yaml; do
  name=$(basename "$tree" .yaml)
  # Each example names its plot extent and streamline starts in a "# plot:" comment.
  read -r -a args <<< "$(sed -n 's/^# plot: //p' "$tree")"
  build/bin/vfleet-field plot "$tree" -o "$out/$name.png" "${args[@]}"
  echo "  $out/$name.png"
done
echo "main job: $(ls "$out"/*.png | wc -l) figures in $out/"
