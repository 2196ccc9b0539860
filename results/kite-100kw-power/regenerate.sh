#!/usr/bin/env bash
# Regenerates the bundled kite's power results: the Pareto sweep of the
# critical velocity by the truth model against the power loss first (its
# pareto.csv then appears in the review), then the main job, `tether run`
# (the optimization, its profile and the review of the optimum).  Every
# file is deterministic: a rerun on the same build leaves them unchanged.
# Run from the repository root after building:
#   bash results/kite-100kw-power/regenerate.sh [build/tether]
set -euo pipefail
tether=${1:-build/tether}
rm -rf results/kite-100kw-power/pareto
"$tether" pareto problems/kite-100kw-power.yaml >/dev/null
"$tether" run problems/kite-100kw-power.yaml >/dev/null
