#!/usr/bin/env bash
# Regenerates the approximate-against-exact tables: the seed's three cases
# at the seed's velocities, and the realistic problems over cell counts at
# the default velocities (their snap velocity and 0.5 to 1.2 x critical).
# Run from the repository root after building:
#   bash results/compare/regenerate.sh [build/tether]
set -euo pipefail
tether=${1:-build/tether}
out=results/compare
"$tether" compare problems/ha2021-n15.yaml --velocities 7,13,14 --out "$out/ha2021-n15"
"$tether" compare problems/ha2021-n100.yaml --velocities 20,34,37 --out "$out/ha2021-n100"
"$tether" compare problems/ha2021-n1000.yaml --velocities 70,113,114 --out "$out/ha2021-n1000"
"$tether" compare problems/kite-100kw.yaml --cells 15,100,1000 --out "$out/kite-100kw"
"$tether" compare problems/rigid-wing.yaml --cells 15,50,500 --out "$out/rigid-wing"
"$tether" compare problems/large-slack.yaml --cells 15,100,1000 --out "$out/large-slack"
