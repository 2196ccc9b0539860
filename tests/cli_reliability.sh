#!/usr/bin/env bash
# cli_reliability.sh TETHER: `tether reliability`.
#  - prints the contract's keys and writes reliability.csv (one row per
#    realisation) and reliability.yaml (with the seed and the input's hash);
#  - 1 and 2 threads give byte-identical files;
#  - the first break probability is stated (closed form) with a working load;
#  - a file without the section, a bad modulus, bad options are errors;
#  - designs for reliability: a quantile objective or a reliability
#    constraint without the section, and first_break_probability_max
#    without a working load, are located errors; `tether optimize` of an
#    energy_quantile job writes reliability_recheck, whose re-check equals
#    `tether reliability` on the optimum it wrote, byte-identical for 1 and
#    2 threads; a Pareto sweep of energy_quantile runs.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# the bundled kite without its own reliability section, as the base
base=$scratch/base.yaml
sed '/^reliability:/,/^job:/{/^job:/!d}' tests/data/kite-massless.yaml >"$base"
problem=$scratch/kite.yaml
sed 's/^job: optimize/reliability: {weibull_modulus: 20, samples: 2000, seed: 7}\njob: optimize/' \
  "$base" >"$problem"
"$tether" reliability "$problem" --out "$scratch/one" --threads 1 >"$scratch/one.out"
code=$?
[ "$code" -eq 0 ] && pass "reliability runs" || fail "reliability exit $code"
missing=""
for key in samples seed quantile energy_to_failure elongation_at_failure first_break_force \
  critical_velocity full_progression_probability arrest_probability first_break_probability; do
  grep -q "^$key:" "$scratch/one.out" || missing="$missing $key"
done
for key in mean median quantile quantile_low quantile_high; do
  grep -q "^  $key:" "$scratch/one.out" || missing="$missing $key"
done
[ -z "$missing" ] && pass "every contract key is printed" || fail "missing keys:$missing"
rows=$(($(wc -l <"$scratch/one/reliability.csv") - 1))
[ "$rows" = 2000 ] && pass "reliability.csv: one row per realisation" || fail "reliability.csv: $rows rows"
sha=$(sha256sum "$problem" | cut -d' ' -f1)
grep -q "input_sha256: $sha" "$scratch/one/reliability.yaml" && grep -q "^seed: 7" "$scratch/one/reliability.yaml" &&
  pass "reliability.yaml carries the seed and the input's hash" || fail "reliability.yaml provenance"
"$tether" reliability "$problem" --out "$scratch/two" --threads 2 >/dev/null
if cmp -s "$scratch/one/reliability.csv" "$scratch/two/reliability.csv" &&
  cmp -s "$scratch/one/reliability.yaml" "$scratch/two/reliability.yaml"; then
  pass "1 and 2 threads give byte-identical files"
else
  fail "1 and 2 threads differ"
fi
expect 2 "no reliability: section" "$tether" reliability "$base" --out "$scratch/none"
sed 's/^job: optimize/reliability: {weibull_modulus: [20], seed: 7}\njob: optimize/' "$base" >"$scratch/bad.yaml"
expect 2 "bad.yaml:[0-9]+:[0-9]+: error: 'reliability.weibull_modulus' must be a number or a mapping" \
  "$tether" reliability "$scratch/bad.yaml"
sed 's/^job: optimize/reliability: {weibull_modulus: 20}\njob: optimize/' "$base" >"$scratch/noseed.yaml"
expect 2 "missing required key 'reliability.seed'" "$tether" reliability "$scratch/noseed.yaml"
expect 2 "--samples '5': must be a whole number from 10" "$tether" reliability "$problem" --samples 5
[ -e "$scratch/none" ] && fail "a folder was made for a bad input" || pass "no folder made for a bad input"
# the review of a file with the section shows the same Monte Carlo
"$tether" review "$problem" --out "$scratch/review" >/dev/null 2>&1
median=$(awk '/^energy_to_failure:/ { m = 1 } m && $1 == "median:" { print $2; exit }' "$scratch/one.out")
shown=$(printf '%.6g' "$median")
if grep -q 'id="reliability-table"' "$scratch/review/review.html" && [ -s "$scratch/review/fragility.svg" ] &&
  [ -s "$scratch/review/reliability.svg" ] && grep -q "| energy to failure \[J\] | [^|]* | [^|]* | $shown |" "$scratch/review/review.md" &&
  grep -q "Under strength scatter (Weibull modulus 20" "$scratch/review/review.md"; then
  pass "the review shows the reliability section (median energy $shown J as tether reliability), its figures and a verdict sentence"
else
  fail "the review's reliability section is missing or differs (median $shown)"
fi
# ---- designs for reliability ----
sed 's/objective: energy_to_failure/objective: energy_quantile/' "$base" >"$scratch/noq.yaml"
expect 2 "noq.yaml:[0-9]+:[0-9]+: error: 'energy_quantile' is a quantity under strength scatter: it needs a reliability: section" \
  "$tether" check "$scratch/noq.yaml"
sed 's/    safety_factor: 1.5/    safety_factor: 1.5\n    arrest_probability_min: 0.9/' "$base" >"$scratch/noa.yaml"
expect 2 "noa.yaml:[0-9]+:[0-9]+: error: 'arrest_probability_min' is a quantity under strength scatter" \
  "$tether" optimize "$scratch/noa.yaml" --out "$scratch/noa"
sed -e '/working_load: 30000/d' -e '/safety_factor: 1.5/d' \
  -e 's/    mass_max: 20/    mass_max: 20\n    first_break_probability_max: 1.0e-4/' "$problem" >"$scratch/nowl.yaml"
expect 2 "nowl.yaml:[0-9]+:[0-9]+: error: 'design.constraints.first_break_probability_max' is the probability" \
  "$tether" check "$scratch/nowl.yaml"
sed 's/    first_break_probability_max: 1.0e-4/    first_break_probability_max: 1.5/' "$scratch/nowl.yaml" >"$scratch/big.yaml"
expect 2 "first_break_probability_max" "$tether" check "$scratch/big.yaml"
[ -e "$scratch/noa" ] && fail "a folder was made for a bad design for reliability" ||
  pass "no folder made for a bad design for reliability"
# a small design for reliability: 20-60 cells
sed -e 's/objective: energy_to_failure/objective: energy_quantile/' -e 's/cells:          {min: 20, max: 400}/cells:          {min: 20, max: 60}/' \
  -e 's/max_evaluations: 20000/max_evaluations: 3000/' \
  -e 's/    safety_factor: 1.5/    safety_factor: 1.5\n    arrest_probability_min: 0.9/' "$problem" >"$scratch/rq.yaml"
"$tether" optimize "$scratch/rq.yaml" --out "$scratch/rq1" --threads 1 >"$scratch/rq1.out" 2>&1
code=$?
# (TETHER_TEST_LIGHT, the fast tier: one run; the slow tier compares the
# two thread counts' files)
[ -z "${TETHER_TEST_LIGHT:-}" ] && "$tether" optimize "$scratch/rq.yaml" --out "$scratch/rq2" --threads 2 >/dev/null 2>&1
recheck=$(awk '/^reliability_recheck:/ { r = 1 } r && $1 == "recheck:" { print $2; exit }' "$scratch/rq1/optimize.yaml")
"$tether" reliability "$scratch/rq1/optimum.yaml" --out "$scratch/rqr" >"$scratch/rqr.out"
direct=$(awk '/^energy_to_failure:/ { m = 1 } m && $1 == "quantile:" { print $2; exit }' "$scratch/rqr.out")
if [ "$code" -eq 0 ] && [ -n "$recheck" ] && [ "$recheck" = "$direct" ] &&
  grep -q "^    agree: true" "$scratch/rq1/optimize.yaml" && grep -q "^  passed: true" "$scratch/rq1/optimize.yaml"; then
  pass "optimize energy_quantile: re-check $recheck J is tether reliability's on the optimum, search and re-check agree"
else
  fail "optimize energy_quantile: exit $code, re-check '$recheck', tether reliability '$direct'"
fi
if [ -z "${TETHER_TEST_LIGHT:-}" ]; then
  same=1
  for f in optimize.yaml optimum.yaml profile.csv history.csv optimize.md; do
    cmp -s "$scratch/rq1/$f" "$scratch/rq2/$f" || same=0
  done
  [ "$same" = 1 ] && pass "a design for reliability: 1 and 2 threads give byte-identical files" ||
    fail "a design for reliability differs between 1 and 2 threads"
fi
# issue 26: optimize.md says what the profile covered (its count and range
# of the 41 counts in the bounds), never "every whole cell count"
profiled=$(($(wc -l <"$scratch/rq1/profile.csv") - 1))
if grep -q "Profiled over $profiled of the 41 whole cell counts from 20 to 60 (a grid, then" "$scratch/rq1/optimize.md" &&
  grep -q "optimized at $profiled of the 41 whole cell counts from 20 to 60" "$scratch/rq1/optimize.md" &&
  ! grep -q "every whole cell count" "$scratch/rq1/optimize.md"; then
  pass "optimize.md of a design for reliability: $profiled of the 41 cell counts from 20 to 60 profiled"
else
  fail "optimize.md's profile ($profiled rows): $(grep -o "Profiled over [^(]*" "$scratch/rq1/optimize.md")"
fi
# the review of the optimum judges its constraints as the job did: no NaN,
# the first-break probability and the sampled arrest probability stated
"$tether" review "$scratch/rq1/optimum.yaml" --out "$scratch/rq1/review" >/dev/null 2>&1
if grep -q "The design meets every constraint" "$scratch/rq1/review/review.md" &&
  ! grep -qi "| nan |" "$scratch/rq1/review/review.md" &&
  grep -q "^| arrest_probability_min | Monte Carlo (the re-check) | arrest_probability | [0-9.]* |" "$scratch/rq1/review/review.md"; then
  pass "the review of a design for reliability finds it feasible, every constraint value finite"
else
  fail "the review of a design for reliability: $(grep -i "infeasible\|nan" "$scratch/rq1/review/review.md" | head -2)"
fi
sed -e '/^pareto:/,/^  range:/d' -e 's/^job: optimize/pareto: {minimize: mass, maximize: energy_quantile, points: 2, range: [18, 22]}\njob: optimize/' \
  "$scratch/rq.yaml" >"$scratch/rp.yaml"
"$tether" pareto "$scratch/rp.yaml" --out "$scratch/rp" --threads 2 >/dev/null 2>&1
code=$?
if [ "$code" -eq 0 ] && head -1 "$scratch/rp/pareto.csv" | grep -q "energy_quantile"; then
  pass "a Pareto sweep of mass against energy_quantile runs ($(($(wc -l <"$scratch/rp/pareto.csv") - 1)) points)"
else
  fail "pareto energy_quantile: exit $code"
fi
# --resume of a sampled sweep: the kept point is re-assessed as the job
# reported it, the removed one recomputed: the files equal the fresh run's
cp -r "$scratch/rp" "$scratch/rp-resume"
rm -f "$scratch"/rp-resume/pareto/point-2.* "$scratch"/rp-resume/pareto/point-02.*
"$tether" pareto "$scratch/rp.yaml" --out "$scratch/rp-resume" --threads 2 --resume >/dev/null 2>&1
same=1
for f in pareto.csv pareto.yaml pareto-rejected.csv pareto.md; do
  cmp -s "$scratch/rp/$f" "$scratch/rp-resume/$f" || same=0
done
[ "$same" = 1 ] && pass "a resumed sweep of energy_quantile gives the fresh run's files" ||
  fail "a resumed sweep of energy_quantile differs: $(diff "$scratch/rp/pareto.csv" "$scratch/rp-resume/pareto.csv" | head -3 | tr '\n' ' ')"
# Ctrl-C keeps the finished blocks of realisations; --resume reads them
# back (bad ones: a number not in its form, an empty file, CRLF line ends,
# are reported, the first located, and recomputed; one of another seed is
# recomputed without a word) and writes the uninterrupted run's files
big=$scratch/big.yaml
sed 's/samples: 2000, seed: 7/samples: 40000, seed: 7/' "$problem" >"$big"
"$tether" reliability "$big" --out "$scratch/big-full" --threads 1 >/dev/null
"$tether" reliability "$big" --out "$scratch/big" --threads 1 >/dev/null 2>"$scratch/big.err" &
pid=$!
wait_for_files "$scratch/big/reliability-blocks" '^block-.*\.txt$' 6
kill -INT "$pid"
wait "$pid"
code=$?
saved=$(ls "$scratch/big/reliability-blocks" | grep -c '^block-.*\.txt$')
status=$(awk '$1 == "status:" { print $2; exit }' "$scratch/big/reliability.yaml" 2>/dev/null)
if [ "$code" -eq 1 ] && [ "$status" = interrupted ] && [ "$saved" -ge 6 ] && [ "$saved" -lt 40 ] &&
  grep -q -- "--resume" "$scratch/big.err"; then
  pass "SIGINT: exit 1, status interrupted, $saved of 40 blocks kept"
else
  fail "SIGINT: exit $code, status '$status', $saved blocks kept: $(head -c 300 "$scratch/big.err")"
fi
sed -i '8s/^[^ ]*/nan/' "$scratch/big/reliability-blocks/block-000002.txt"
sed -i 's/^seed 7$/seed 8/' "$scratch/big/reliability-blocks/block-000003.txt"
: >"$scratch/big/reliability-blocks/block-000004.txt"
sed -i 's/$/\r/' "$scratch/big/reliability-blocks/block-000005.txt"
"$tether" reliability "$big" --out "$scratch/big" --threads 2 --resume >"$scratch/resume.out" 2>"$scratch/resume.err"
code=$?
resumed=$(awk '$1 == "blocks_resumed:" { print $2 }' "$scratch/resume.out")
computed=$(awk '$1 == "blocks_computed:" { print $2 }' "$scratch/resume.out")
if [ "$code" -eq 0 ] && [ "$resumed" = $((saved - 4)) ] && [ "$computed" = $((40 - saved + 4)) ] &&
  grep -Eq "warning: 3 saved blocks of realisations did not read back.*block-000002\.txt:8:1: field 1 \('nan'\)" "$scratch/resume.err" &&
  cmp -s "$scratch/big-full/reliability.csv" "$scratch/big/reliability.csv" &&
  cmp -s "$scratch/big-full/reliability.yaml" "$scratch/big/reliability.yaml" &&
  [ ! -e "$scratch/big/reliability-blocks" ]; then
  pass "--resume: $resumed blocks read back, 3 bad and 1 foreign recomputed ($computed), the uninterrupted run's files, blocks removed"
else
  fail "--resume: exit $code, resumed '$resumed' computed '$computed' of $saved saved: $(head -c 400 "$scratch/resume.err")"
fi

# issue 26: --progress into a file: one line per update ("\n", never "\r"),
# at most one a second (so at most 2 + the seconds the run took), and the
# last one, with every block done
started=$(date +%s.%N)
"$tether" reliability "$problem" --samples 60000 --threads 1 --progress --out "$scratch/progress" \
  >/dev/null 2>"$scratch/progress.err"
code=$?
took=$(awk -v a="$started" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
lines=$(wc -l <"$scratch/progress.err")
last=$(tail -n 1 "$scratch/progress.err")
if [ "$code" -eq 0 ] && ! grep -q $'\r' "$scratch/progress.err" && [ "$lines" -ge 2 ] &&
  awk -v n="$lines" -v t="$took" 'BEGIN { exit !(n <= 2 + t) }' &&
  grep -Eq '^reliability: ([0-9]+) of \1 blocks, ' <<<"$last" &&
  [ "$(tail -c 1 "$scratch/progress.err" | od -An -c | tr -d ' ')" = '\n' ]; then
  pass "--progress into a file: $lines lines in $took s, no carriage return, the last '$last'"
else
  fail "--progress into a file: exit $code, $lines lines in $took s: $(head -c 300 "$scratch/progress.err" | od -c | head -5)"
fi

report
