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

# The bundled 25-point Pareto sweep (exact re-checks included), on one and
# on two threads: best of three runs each.
echo
printf '%-10s %8s %12s\n' sweep threads seconds
for threads in 1 2; do
  best=
  for run in 1 2 3; do
    out=$(mktemp -d)
    s=$("$tether" pareto problems/kite-100kw.yaml --out "$out" --threads "$threads" |
      awk '$1 == "run_time:" { print $2 }')
    rm -rf "$out"
    best=$(awk -v a="$s" -v b="${best:-1e300}" 'BEGIN { print (a < b) ? a : b }')
  done
  printf '%-10s %8s %12s\n' kite-100kw "$threads" "$best"
done

# The bundled optimization job (profile of 381 counts, refinement, exact
# re-check; one thread) and a 400-cell-bound profile: best of five runs.
echo
printf '%-24s %10s %14s %16s %16s\n' job run_time profile_time approx_evals_s exact_evals_s
for job in kite-100kw wide-400; do
  file=problems/kite-100kw.yaml
  if [ "$job" = wide-400 ]; then
    # cells 1-400 and primaries from 0.5 m: the full profile of 400 counts
    file=$(mktemp)
    sed -e 's/cells:          {min: 20, max: 400}/cells:          {min: 1, max: 400}/' \
      -e 's/primary.length: {min: 1.0, max: 20}/primary.length: {min: 0.5, max: 600}/' \
      problems/kite-100kw.yaml >"$file"
  fi
  best=
  for run in 1 2 3 4 5; do
    out=$(mktemp -d)
    line=$("$tether" optimize "$file" --out "$out" | awk '$1 == "run_time:" { r = $2 }
      $1 == "profile_time:" { p = $2 } $1 == "approx:" && e { a = $2 } $1 == "exact:" && e { x = $2 }
      $1 == "evaluations_per_second:" { e = 1 } END { print r, p, a, x }')
    rm -rf "$out"
    set -- $line
    if [ -z "$best" ] || awk -v a="$1" -v b="${best%% *}" 'BEGIN { exit !(a < b) }'; then best=$line; fi
  done
  set -- $best
  printf '%-24s %10.4f %14.4f %16.3g %16.3g\n' "$job" "$1" "$2" "$3" "$4"
  [ "$job" = wide-400 ] && rm -f "$file"
done

# Reliability: 10^4 realisations of the kite's 400-cell optimum (Weibull
# modulus 20) on one and two threads, best of three; and the cost of one
# realisation against one exact evaluation of the same tether.
echo
# (optimum.yaml carries the bundled kite's reliability section: modulus 20,
# 10^4 realisations, seed 7)
file=$(mktemp)
cp results/kite-100kw/optimum.yaml "$file"
printf '%-24s %8s %12s %22s\n' reliability threads seconds seconds_per_realisation
for threads in 1 2; do
  best=
  for run in 1 2 3; do
    out=$(mktemp -d)
    s=$("$tether" reliability "$file" --out "$out" --threads "$threads" | awk '$1 == "run_time:" { print $2 }')
    rm -rf "$out"
    best=$(awk -v a="$s" -v b="${best:-1e300}" 'BEGIN { print (a < b) ? a : b }')
  done
  printf '%-24s %8s %12.4f %22.3g\n' "kite optimum, 400 cells" "$threads" "$best" "$(awk -v b="$best" 'BEGIN { print b / 10000 }')"
done
"$tether" bench "$file" --model exact | awk '$1 == "seconds_per_evaluation:" { printf "one exact evaluation (summary at 1.05 x critical): %.3g s\n", $2 }'
rm -f "$file"

# Designs for reliability: the bundled job (search on 200 common
# realisations per design, polish and re-check on 10^4) on one and two
# threads, best of three; and the cost of one realisation of a 400-cell
# tether in the search (cells fixed at 400 and no first-break limit, which
# 400 cells cannot meet: an evaluation walks the 200 realisations of the
# common sample) against one deterministic evaluation
# by the approximate model.
echo
printf '%-32s %8s %12s %16s\n' "design for reliability" threads run_time evaluations
for threads in 1 2; do
  best=
  for run in 1 2 3; do
    out=$(mktemp -d)
    line=$("$tether" optimize problems/kite-100kw-reliability.yaml --out "$out" --threads "$threads" |
      awk '$1 == "run_time:" { r = $2 } $1 == "evaluations:" { e = $2 } END { print r, e }')
    rm -rf "$out"
    set -- $line
    if [ -z "$best" ] || awk -v a="$1" -v b="${best%% *}" 'BEGIN { exit !(a < b) }'; then best=$line; fi
  done
  set -- $best
  printf '%-32s %8s %12.4f %16s\n' kite-100kw-reliability "$threads" "$1" "$2"
done
file=$(mktemp)
sed -e 's/cells:          {min: 5, max: 400}/cells:          {min: 400, max: 400}/' \
  -e 's/primary.length: {min: 1.0, max: 100}/primary.length: {min: 1.0, max: 1.3}/' \
  -e '/first_break_probability_max/d' problems/kite-100kw-reliability.yaml >"$file"
out=$(mktemp -d)
rate=$("$tether" optimize "$file" --out "$out" --threads 1 |
  awk '$1 == "evaluations_per_second:" { e = 1 } e && $1 == "approx:" { print $2; exit }')
rm -rf "$out" "$file"
out=$(mktemp -d)
det=$("$tether" optimize problems/kite-100kw.yaml --out "$out" |
  awk '$1 == "evaluations_per_second:" { e = 1 } e && $1 == "approx:" { print $2; exit }')
rm -rf "$out"
awk -v r="$rate" -v d="$det" 'BEGIN {
  printf "one realisation of 400 cells in the search: %.3g s; one approximate evaluation: %.3g s; ratio %.0f\n",
    1 / (200 * r), 1 / d, d / (200 * r) }'

# The lumped-mass model (src/MODEL.md section 13): one response at the
# lumped model's own critical velocity (the longest), by cells with one
# segment per element, and by segments per element at 100 cells.
echo
printf '%-8s %10s %10s %10s %14s %22s\n' model cells segments steps step_s seconds_per_evaluation
lumped_bench() {
  "$tether" bench "$1" --model lumped --cells "$2" --repeat 1 |
    awk -v k="$3" '$1 == "cells:" { c = $2 } $1 == "steps:" { n = $2 } $1 == "step:" { h = $2 }
      $1 == "seconds_per_evaluation:" { s = $2 }
      END { printf "%-8s %10s %10s %10s %14.4g %22s\n", "lumped", c, k, n, h, s }'
}
for cells in 10 100 1000; do
  lumped_bench problems/ha2021-n1000.yaml "$cells" 1
done
for segments in 2 4 8; do
  file=$(mktemp)
  sed "/^tether:/i lumped: {segments_per_element: $segments}" problems/ha2021-n1000.yaml >"$file"
  lumped_bench "$file" 100 "$segments"
  rm -f "$file"
done

# Damped against undamped, one response (src/MODEL.md section 13, the
# dashpots' flow): the materials' damping as bundled and with their
# retardation times removed, each at k = 1 and 2 and at 20 m/s (a failing
# snap on both designs, every stage walked), the step refined as the
# tolerance asks (so the steps may differ), and the ratio of the times.
echo
printf '%-14s %4s %12s %12s %12s %12s %8s
' "lumped damped" k steps_none steps_damped s_none s_damped ratio
damped_bench() {
  local name=$1 source=$2 k=$3 plain damped a b
  plain=$(mktemp)
  damped=$(mktemp)
  sed -e '/retardation_time/d' -e '/^load_cases:/,/^[a-z]/{/^load_cases:/d;/^- /d}' "$source" |
    sed "/^tether:/i lumped: {segments_per_element: $k}" >"$plain"
  sed -e '/^load_cases:/,/^[a-z]/{/^load_cases:/d;/^- /d}' "$source" |
    sed "/^tether:/i lumped: {segments_per_element: $k}" >"$damped"
  read -r a as < <("$tether" bench "$plain" --model lumped --velocity 20 --repeat 3 |
    awk '$1 == "seconds_per_evaluation:" { s = $2 } $1 == "steps:" { n = $2 } END { print s, n }')
  read -r b bs < <("$tether" bench "$damped" --model lumped --velocity 20 --repeat 3 |
    awk '$1 == "seconds_per_evaluation:" { s = $2 } $1 == "steps:" { n = $2 } END { print s, n }')
  printf '%-14s %4s %12s %12s %12.4g %12.4g %8.2f\n' "$name" "$k" "$as" "$bs" "$a" "$b" \
    "$(awk -v a="$a" -v b="$b" 'BEGIN { print b / a }')"
  rm -f "$plain" "$damped"
}
for k in 1 2; do
  damped_bench ha2021-n1000 problems/ha2021-n1000.yaml "$k"
  damped_bench "kite optimum" results/kite-100kw/optimum.yaml "$k"
done

# The lumped model's critical velocity, the lowest failing snap (src/MODEL.md
# section 13: first break bisected, a 0.5 % scan, bisection; auto
# discretisation), with the materials' damping as bundled (their
# retardation_time) and undamped (the retardation times removed): the
# answer, the first break, the segments per element auto chose, the
# responses computed (from --progress) and the wall time, on the machine's
# OpenMP threads (the system's case, then each load case's, joined by /).
echo
printf '%-14s %9s %-34s %-34s %-9s %10s %10s\n' "lumped critical" damping critical first_break k responses seconds
lumped_critical() {
  local name=$1 source=$2 damping=$3 file err start end
  file=$(mktemp)
  err=$(mktemp)
  if [ "$damping" = material ]; then
    cp "$source" "$file"
  else
    sed '/retardation_time/d' "$source" >"$file"
  fi
  start=$(date +%s.%N)
  "$tether" critical "$file" --model lumped --progress 2>"$err" |
    awk 'function add(list, x) { return list == "" ? sprintf("%.5g", x) : list "/" sprintf("%.5g", x) }
      $1 == "critical_velocity:" { c = add(c, $2) } $1 == "first_break_velocity:" { f = add(f, $2) }
      $1 == "segments_per_element:" && $2 ~ /^[0-9]+$/ { k = k == "" ? $2 : k "/" $2 }
      END { printf "%s %s %s\n", c, f, k == "" ? "-" : k }' >"$file.out"
  end=$(date +%s.%N)
  local responses
  responses=$(tr '\r' '\n' <"$err" | awk '/ responses/ { for (i = 1; i < NF; ++i) if ($(i + 1) ~ /^responses/) n = $i } END { print n }')
  set -- $(cat "$file.out")
  printf '%-14s %9s %-34s %-34s %-9s %10s %10.3g\n' "$name" "$damping" "$1" "$2" "$3" "$responses" \
    "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')"
  rm -f "$file" "$file.out" "$err"
}
for damping in none material; do
  lumped_critical ha2021-n15 problems/ha2021-n15.yaml "$damping"
  lumped_critical ha2021-n1000 problems/ha2021-n1000.yaml "$damping"
  lumped_critical "kite optimum" results/kite-100kw/optimum.yaml "$damping"
done

# The README's main job (issue 25: steered by the lumped truth model):
# `tether run` on the bundled kite, review included, with its rounds and
# lumped evaluations; then the same for a tight variant (mass_max 23, no
# first_break_probability_max) whose rounds back off.
echo
printf '%-28s %10s %7s %18s %10s\n' "main job" status rounds truth_evaluations seconds
main_job() {
  local name=$1 source=$2 dir start end program
  program="$(cd "$(dirname "$tether")" && pwd)/$(basename "$tether")"
  dir=$(mktemp -d)
  mkdir "$dir/problems"
  cp "$source" "$dir/problems/kite-100kw.yaml"
  start=$(date +%s.%N)
  (cd "$dir" && "$program" run problems/kite-100kw.yaml >/dev/null 2>&1) || true
  end=$(date +%s.%N)
  awk -v name="$name" -v a="$start" -v b="$end" '
    $1 == "status:" && !s { s = $2 } $1 == "rounds_run:" { r = $2 } $1 == "truth_evaluations:" { t = $2 }
    END { printf "%-28s %10s %7s %18s %10.3g\n", name, s, r, t, b - a }' "$dir/results/kite-100kw/optimize.yaml"
  rm -rf "$dir"
}
main_job "kite-100kw" problems/kite-100kw.yaml
tight=$(mktemp)
sed -e 's/^    mass_max: 25$/    mass_max: 23/' -e '/^    first_break_probability_max:/d' \
  problems/kite-100kw.yaml >"$tight"
main_job "kite-100kw, 23 kg, no P_fb" "$tight"
rm -f "$tight"

# Reliability by the lumped-mass model (tether reliability --model lumped):
# 10^3 realisations of the kite's optimum (the truth-steered main job) (Weibull modulus 20,
# seed 7, the materials' damping as bundled), each realisation's lowest
# failing snap under the system and every load case's own (a slack case
# with the system's forces shares the system's), on the machine's OpenMP
# threads, one run: the wall time, per realisation, and what it found.
echo
printf '%-24s %8s %12s %22s  %s\n' "lumped reliability" samples seconds seconds_per_realisation \
  "arrest_probability (system; each load case)"
file=$(mktemp)
out=$(mktemp -d)
cp results/kite-100kw/optimum.yaml "$file"
"$tether" reliability "$file" --model lumped --samples 1000 --out "$out" >"$out/summary.yaml"
awk '$1 == "run_time:" { t = $2 } $1 == "samples:" && s == "" { s = $2 }
  /^arrest_probability:/ { a = 1 } a && $1 == "value:" { p = $2; a = 0 }
  /^load_cases:/ { c = 1; next } c && /^[^ ]/ { c = 0 }
  c && /^  [^ ]/ { name = $1 } c && $1 == "arrest_probability:" { cases = cases " " name " " $2 }
  END { printf "%-24s %8s %12.4g %22.3g  %s;%s\n", "kite optimum", s, t, t / s, p, cases }' \
  "$out/summary.yaml"
rm -rf "$file" "$out"

# The system cost (src/MODEL.md section 15): `tether capacity` on the
# bundled kite's optimum, the design beside the conventional tether at
# equal working load, by each model (the critical velocities of both and
# their arrested snap energies) and by all; and the bundled 11-point power
# sweep (critical velocity by the truth model against the power loss):
# best of three runs each.
echo
printf '%-28s %12s\n' "system cost" seconds
for model in exact approx lumped all; do
  option="--model $model"
  [ "$model" = all ] && option=
  best=
  for run in 1 2 3; do
    start=$(date +%s.%N)
    "$tether" capacity results/kite-100kw/optimum.yaml $option >/dev/null
    s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
    best=$(awk -v a="$s" -v b="${best:-1e300}" 'BEGIN { print (a < b) ? a : b }')
  done
  printf '%-28s %12.4f\n' "capacity --model $model" "$best"
done
best=
for run in 1 2 3; do
  out=$(mktemp -d)
  s=$("$tether" pareto problems/kite-100kw-power.yaml --out "$out" | awk '$1 == "run_time:" { print $2 }')
  rm -rf "$out"
  best=$(awk -v a="$s" -v b="${best:-1e300}" 'BEGIN { print (a < b) ? a : b }')
done
printf '%-28s %12.4f\n' "pareto kite-100kw-power" "$best"
