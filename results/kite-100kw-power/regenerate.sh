#!/usr/bin/env bash
# Regenerates the bundled kite's power results: the file's job, `tether
# run`, the Pareto sweep of the critical velocity by the truth model
# against the power loss, then the review of its best point within the
# design's own power-loss limit, with the front beside it.  Every file is
# deterministic: a rerun on the same build leaves them unchanged.
# Run from the repository root after building:
#   bash results/kite-100kw-power/regenerate.sh [build/tether]
set -euo pipefail
tether=${1:-build/tether}
rm -rf results/kite-100kw-power/pareto
"$tether" run problems/kite-100kw-power.yaml >/dev/null
