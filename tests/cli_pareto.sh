#!/usr/bin/env bash
# cli_pareto.sh TETHER: Pareto sweeps from the command line.
#  - one and two threads give identical files;
#  - Ctrl-C keeps every finished point (exit 1, status interrupted), and
#    --resume finishes the sweep with the same files as an uninterrupted
#    run, reusing the finished points;
#  - every exported point file loads; bad options are usage errors.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

small=tests/data/good/pareto-small.yaml
"$tether" pareto "$small" --out "$scratch/t1" --threads 1 >"$scratch/t1.out"
code1=$?
"$tether" pareto "$small" --out "$scratch/t2" --threads 2 >/dev/null
code2=$?
if [ "$code1" -eq 0 ] && [ "$code2" -eq 0 ] && diff -r "$scratch/t1" "$scratch/t2" >/dev/null; then
  pass "one and two threads give identical files ($(ls "$scratch/t1" "$scratch/t1/pareto" | wc -l) entries)"
else
  fail "threads differ: $(diff -r "$scratch/t1" "$scratch/t2" | head -5)"
fi
for f in pareto.csv pareto.md pareto.yaml pareto-rejected.csv; do
  [ -s "$scratch/t1/$f" ] && pass "$f written" || fail "$f missing"
done
header=$(head -n 1 "$scratch/t1/pareto.csv")
if [ "$header" = "point,mass,energy_to_failure,energy_to_failure_approx,gap,marginal,primary.area,slack_ratio,first_break_force,strength_ratio,tailoring_margin,energy_gain,feasible" ]; then
  pass "pareto.csv has the contract's columns"
else
  fail "pareto.csv header: $header"
fi
# issue 26: every numeric column of pareto.md names its unit ("-": a ratio)
mdheader=$(grep -m 1 '^| point |' "$scratch/t1/pareto.md")
if [ "$mdheader" = "| point | mass [kg] | energy_to_failure [J] | gap [-] | marginal [J/kg] | primary.area [m^2] | slack_ratio [-] | energy gain [-] |" ]; then
  pass "pareto.md's header gives every numeric column its unit"
else
  fail "pareto.md header: $mdheader"
fi
rows=$(($(wc -l <"$scratch/t1/pareto.csv") - 1))
rejected=$(($(wc -l <"$scratch/t1/pareto-rejected.csv") - 1))
[ $((rows + rejected)) -eq 6 ] && pass "$rows exported + $rejected rejected = 6 points, none dropped" || fail "$rows + $rejected != 6"
ok=1
for point in $(tail -n +2 "$scratch/t1/pareto.csv" | cut -d, -f1); do
  file=$(printf '%s/t1/pareto/point-%02d.yaml' "$scratch" "$point")
  "$tether" check "$file" >/dev/null || ok=0
done
[ "$ok" -eq 1 ] && pass "every exported point file loads" || fail "a point file does not load"

# Ctrl-C and --resume, on a sweep slow enough to interrupt
sed 's/optimizer: {max_evaluations: 4000, seed: 4}/optimizer: {max_evaluations: 400000, relative_tolerance: 1.0e-13, seed: 4}/; s/points: 6/points: 8/' \
  "$small" >"$scratch/heavy.yaml"
start=$(date +%s.%N)
"$tether" pareto "$scratch/heavy.yaml" --out "$scratch/full" --threads 2 >/dev/null
elapsed=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.2f", (e - s) / 2.5 }')
timeout --preserve-status -s INT "$elapsed" "$tether" pareto "$scratch/heavy.yaml" --out "$scratch/cut" --threads 2 \
  >/dev/null 2>"$scratch/stderr"
code=$?
kept=$(ls "$scratch/cut/pareto/" 2>/dev/null | grep -c 'run.yaml$')
status=$(awk '$1 == "status:" { print $2; exit }' "$scratch/cut/pareto.yaml" 2>/dev/null)
if [ "$code" -eq 1 ] && [ "$status" = interrupted ] && [ "$kept" -lt 8 ] && grep -q -- --resume "$scratch/stderr"; then
  pass "SIGINT after ${elapsed} s: exit 1, status interrupted, $kept of 8 points kept"
else
  fail "SIGINT: exit $code, status $status, $kept points kept"
fi
"$tether" pareto "$scratch/heavy.yaml" --out "$scratch/cut" --threads 2 --resume >"$scratch/resume.out"
resumed=$(awk '$1 == "resumed:" { print $2 }' "$scratch/resume.out")
if diff -r "$scratch/full" "$scratch/cut" >/dev/null && [ "$resumed" = "$kept" ]; then
  pass "--resume reuses the $resumed kept points and gives the uninterrupted sweep's files"
else
  fail "resumed sweep differs (resumed $resumed of $kept): $(diff -r "$scratch/full" "$scratch/cut" | head -5)"
fi

# A saved run record that does not read back (not a number, out of range,
# a wrong type) is reported at its line and column and its point
# recomputed; the files are then the uninterrupted sweep's
cp -r "$scratch/full" "$scratch/bad"
sed -i 's/^  primary.area: .*/  primary.area: .nan/' "$scratch/bad/pareto/point-02.run.yaml"
sed -i 's/^  slack_ratio: .*/  slack_ratio: 1e300/' "$scratch/bad/pareto/point-03.run.yaml"
sed -i 's/^point: .*/point: [4]/' "$scratch/bad/pareto/point-04.run.yaml"
"$tether" pareto "$scratch/heavy.yaml" --out "$scratch/bad" --threads 2 --resume \
  >"$scratch/bad.out" 2>"$scratch/bad.err"
resumed=$(awk '$1 == "resumed:" { print $2 }' "$scratch/bad.out")
if [ "$resumed" = 5 ] && grep -Eq "warning: 3 saved run records did not read back.*point-02.run.yaml:[0-9]+:[0-9]+: .*primary.area" "$scratch/bad.err" &&
  diff -r "$scratch/full" "$scratch/bad" >/dev/null; then
  pass "bad run records are reported (located) and their points recomputed: $(head -c 200 "$scratch/bad.err")"
else
  fail "bad run records: resumed $resumed, $(cat "$scratch/bad.err"), $(diff -r "$scratch/full" "$scratch/bad" | head -3)"
fi

# `tether run` on a job: pareto file: the front, then its review beside it
mkdir -p "$scratch/run"
cp "$small" "$scratch/run/"
(cd "$scratch/run" && "$tether" run pareto-small.yaml >/dev/null 2>&1)
if [ -s "$scratch/run/results/pareto-small/pareto.csv" ] &&
  grep -q 'id="pareto-table"' "$scratch/run/results/pareto-small/review/review.html"; then
  pass "run with job: pareto writes the front and a review that shows it"
  # the review is of the front's best point (the file sets no mass limit: the last one)
  last=$(tail -n 1 "$scratch/run/results/pareto-small/pareto.csv" | cut -d, -f1)
  want=$(printf 'point-%02d.yaml' "$last")
  if grep -q "$want" "$scratch/run/results/pareto-small/review/review.md"; then
    pass "the review shows the front's best point ($want)"
  else
    fail "the review does not show $want"
  fi
else
  fail "run with job: pareto: no front or no review with it"
fi

expect 2 "--threads '0'" "$tether" pareto "$small" --threads 0
expect 2 "no pareto: section" "$tether" pareto tests/data/good/optimize-slack.yaml
expect 2 "unknown option '--fast'" "$tether" pareto "$small" --fast
expect 2 "^tests/data/bad/pareto_reversed.yaml:11:73: error:" "$tether" pareto tests/data/bad/pareto_reversed.yaml
expect 1 "cannot" "$tether" pareto "$small" --out /proc/forbidden/dir

report
