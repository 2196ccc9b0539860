#!/usr/bin/env bash
# cli_reliability.sh TETHER: `tether reliability`.
#  - prints the contract's keys and writes reliability.csv (one row per
#    realisation) and reliability.yaml (with the seed and the input's hash);
#  - 1 and 2 threads give byte-identical files;
#  - the first break probability is stated (closed form) with a working load;
#  - a file without the section, a bad modulus, bad options are errors.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# the bundled kite without its own reliability section, as the base
base=$scratch/base.yaml
sed '/^reliability:/,/^job:/{/^job:/!d}' problems/kite-100kw.yaml >"$base"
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
report
