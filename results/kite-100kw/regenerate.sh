#!/usr/bin/env bash
# Regenerates the bundled kite's results: the Pareto sweep first (its
# pareto.csv then appears in the review), then the main job, `tether run`
# (the optimization, its profile and the review of the optimum).  Every
# file is deterministic: a rerun on the same build leaves them unchanged.
# Run from the repository root after building:
#   bash results/kite-100kw/regenerate.sh [build/tether]
set -euo pipefail
tether=${1:-build/tether}
rm -rf results/kite-100kw/pareto
"$tether" pareto problems/kite-100kw.yaml >/dev/null
"$tether" run problems/kite-100kw.yaml >/dev/null
