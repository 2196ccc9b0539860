#!/usr/bin/env bash
# Regenerates the seed cases' snap responses at the seed's velocities
# (figures 7-12 of Ha 2021): for each problem and velocity a summary
# (YAML), a time history and an event list (CSV).  Run from the repository
# root after building: bash results/ha2021/regenerate.sh [build/tether]
set -euo pipefail
tether=${1:-build/tether}
out=results/ha2021
run() {
  local cells=$1 velocity=$2
  local stem="$out/n${cells}-v${velocity}"
  "$tether" simulate "problems/ha2021-n${cells}.yaml" --model exact --velocity "$velocity" \
    --history "$stem-history.csv" --events "$stem-events.csv" --samples 2000 >"$stem.yaml.tmp"
  mv "$stem.yaml.tmp" "$stem.yaml"
}
for v in 7 13 14; do run 15 "$v"; done
for v in 20 34 37; do run 100 "$v"; done
for v in 70 113 114; do run 1000 "$v"; done
for cells in 15 100 1000; do
  "$tether" critical "problems/ha2021-n${cells}.yaml" >"$out/n${cells}-critical.yaml.tmp"
  mv "$out/n${cells}-critical.yaml.tmp" "$out/n${cells}-critical.yaml"
done
