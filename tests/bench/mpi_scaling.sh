#!/usr/bin/env bash
# mpi_scaling.sh [BUILD]: strong scaling of the MPI build (-DTETHER_MPI=ON,
# default build-mpi/) on this machine: a reliability run of 10^5
# realisations of the bundled reliability kite and the bundled 25-point
# Pareto sweep, each on 1 and 2 ranks of 1 thread (best of three runs),
# against the single process.  Prints the speed-up, the parallel
# efficiency, the units' figures the run reports (`units:` on standard
# output: mean and longest compute time of a unit, rank 0's own time per
# unit for messages and accepting, a rank's wait for its next unit) and
# the rank count at which the model below puts the efficiency under 80 %.
# Timings only; nothing is asserted.  Run from the repository root.
#
# The model: U units of mean compute time c, the longest c_max, each
# costing rank 0 o seconds (it hands units out and accepts them one at a
# time) and its rank a wait i.  On N ranks dynamic scheduling ends within
# one unit of the even share, and rank 0 can serve at most 1/o units per
# second:
#   T(N) = max((U (c + i)) / N + c_max (1 - 1/N),  U o),   E(N) = U c / (N T(N)).
set -euo pipefail
build=${1:-build-mpi}
mpi=(mpirun --oversubscribe --bind-to none --mca btl_vader_single_copy_mechanism none)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# best_of CMD...: the fastest of three runs' wall time, and that run's
# standard output in $scratch/best.out
best_of() {
  local best="" run start end t
  for run in 1 2 3; do
    rm -rf "$scratch/out"
    start=$(date +%s.%N)
    "$@" --out "$scratch/out" >"$scratch/run.out"
    end=$(date +%s.%N)
    t=$(awk -v s="$start" -v e="$end" 'BEGIN { printf "%.3f", e - s }')
    if [ -z "$best" ] || awk -v a="$t" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$t
      cp "$scratch/run.out" "$scratch/best.out"
    fi
  done
  echo "$best"
}

units() { # KEY: from the best run's units: mapping
  awk -v key="$1:" '$1 == "units:" { u = 1; next } u && $1 == key { print $2; exit }' "$scratch/best.out"
}

row() { # NAME SINGLE_WALL
  local name=$1 single=$2 one two
  one=$(best_of "${mpi[@]}" -n 1 "${@:3}")
  local c1 cmax1
  c1=$(units compute_mean)
  cmax1=$(units compute_max)
  two=$(best_of "${mpi[@]}" -n 2 "${@:3}")
  local n c cmax o i
  n=$(units computed)
  c=$(units compute_mean)
  cmax=$(units compute_max)
  o=$(units owner_per_unit)
  i=$(units idle_per_unit)
  awk -v name="$name" -v s="$single" -v one="$one" -v two="$two" -v n="$n" -v c="$c1" \
    -v cmax="$cmax1" -v o="$o" -v i="$i" -v c2="$c" 'BEGIN {
    speedup = one / two
    printf "%-22s single %6.2f s | 1 rank %6.2f s | 2 ranks %6.2f s | speed-up %.2f, efficiency %.0f %%\n",
      name, s, one, two, speedup, 100 * speedup / 2
    printf "%-22s %d units: compute mean %.4f s (on 2 ranks %.4f), longest %.4f s; rank 0 per unit %.2e s, wait per unit %.2e s\n",
      "", n, c, c2, cmax, o, i
    printf "%-22s overhead per unit %.2f %% of its compute time\n", "", 100 * (o + i) / c
    for (N = 1; N <= 100000; N++) {
      T = n * (c + i) / N + cmax * (1 - 1 / N)
      if (n * o > T) T = n * o
      E = n * c / (N * T)
      if (E < 0.8) break
    }
    printf "%-22s model: efficiency under 80 %% from %d ranks", "", N
    # the same job with 100 times the units (10^7 realisations, a 2500-point study)
    for (M = 1; M <= 1000000; M++) {
      T = 100 * n * (c + i) / M + cmax * (1 - 1 / M)
      if (100 * n * o > T) T = 100 * n * o
      if (100 * n * c / (M * T) < 0.8) break
    }
    printf "; with 100 times the units from %d ranks\n", M
  }'
}

echo "strong scaling on $(nproc) cores, 1 thread per rank (best of 3 wall times)"
rel=problems/kite-100kw-reliability.yaml
single=$(best_of "$build/tether-single" reliability "$rel" --samples 100000 --threads 1)
row "reliability 10^5" "$single" "$build/tether" reliability "$rel" --samples 100000 --threads 1
single=$(best_of "$build/tether-single" pareto problems/kite-100kw.yaml --threads 1)
row "pareto (25 points)" "$single" "$build/tether" pareto problems/kite-100kw.yaml --threads 1
