#!/usr/bin/env bash
# Regenerates the bundled kite's design for reliability: `tether run` on
# problems/kite-100kw-reliability.yaml (the optimization of the 5 %
# quantile of the energy to failure under first_break_probability_max
# 1e-4, its re-check on 10000 realisations, and the review of the
# optimum).  Every file is deterministic: a rerun on the same build, on any
# number of threads, leaves them unchanged.  Run from the repository root
# after building:
#   bash results/kite-100kw-reliability/regenerate.sh [build/tether]
set -euo pipefail
tether=${1:-build/tether}
"$tether" run problems/kite-100kw-reliability.yaml >/dev/null
