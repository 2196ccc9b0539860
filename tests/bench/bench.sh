#!/usr/bin/env bash
# bench.sh [TETHER]: the benchmark figures quoted in closing notes.
# Timings only; nothing here is asserted.  Run from the repository root
# after a Release build.  The seed paper's own figures, for comparison:
# exact model 10 min (1000 cells) and over 1 h (10,000 cells); approximate
# model 5 s (1000 cells) and 10 s (10,000 cells).
set -euo pipefail
tether=${1:-build/tether}
problem=problems/ha2021-n1000.yaml
printf '%-8s %10s %14s %22s\n' model cells evaluations seconds_per_evaluation
for model in exact approx; do
  for cells in 10 1000 10000 100000 1000000; do
    "$tether" bench "$problem" --model "$model" --cells "$cells" |
      awk -v model="$model" '$1 == "cells:" { c = $2 } $1 == "evaluations:" { e = $2 }
        $1 == "seconds_per_evaluation:" { s = $2 }
        END { printf "%-8s %10s %14s %22s\n", model, c, e, s }'
  done
done
