#!/usr/bin/env bash
# Regenerates every committed result under results/ (and the histories
# that are not committed), byte for byte on the same build: the seed cases'
# responses, the approximate-against-exact tables, and the bundled kite's
# Pareto sweep, optimization and review.  Run from the repository root
# after building:  bash results/regenerate.sh [build/tether]
# (or: cmake --build build --target results)
set -euo pipefail
tether=${1:-build/tether}
here=$(dirname "$0")
bash "$here/ha2021/regenerate.sh" "$tether"
bash "$here/compare/regenerate.sh" "$tether"
bash "$here/kite-100kw/regenerate.sh" "$tether"
bash "$here/kite-100kw-reliability/regenerate.sh" "$tether"
bash "$here/kite-100kw-power/regenerate.sh" "$tether"
