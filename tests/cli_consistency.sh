#!/usr/bin/env bash
# cli_consistency.sh TETHER: the commands agree with each other on the
# bundled problems, and the seed cases keep their calibration.
#  - the seed problems' critical velocities lie in the brackets their
#    files promise: (13, 14], (34, 37], (113, 114] m/s;
#  - just above the critical velocity `simulate` fails the tether and its
#    dissipated_energy equals `capacity`'s energy_to_failure (1e-9);
#    just below it `simulate` arrests it;
#  - a history holds at least --samples rows and every event instant.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
value() { awk -v k="$1:" '$1 == k { print $2 }'; }

bracket() {
  local file=$1 lo=$2 hi=$3
  local u
  u=$("$tether" critical "$file" | value critical_velocity)
  if awk -v u="$u" -v lo="$lo" -v hi="$hi" 'BEGIN { exit !(u > lo && u <= hi) }'; then
    pass "$file: critical velocity $u in ($lo, $hi]"
  else
    fail "$file: critical velocity $u not in ($lo, $hi]"
  fi
}
bracket problems/ha2021-n15.yaml 13 14
bracket problems/ha2021-n100.yaml 34 37
bracket problems/ha2021-n1000.yaml 113 114

for file in problems/*.yaml; do
  u=$("$tether" critical "$file" | value critical_velocity)
  w=$("$tether" capacity "$file" --model exact | value energy_to_failure)
  above=$(awk -v u="$u" 'BEGIN { printf "%.17g", u * 1.0001 }')
  below=$(awk -v u="$u" 'BEGIN { printf "%.17g", u * 0.9999 }')
  "$tether" simulate "$file" --velocity "$above" >"$scratch/above.yaml"
  "$tether" simulate "$file" --velocity "$below" >"$scratch/below.yaml"
  outcome_above=$(value outcome <"$scratch/above.yaml")
  outcome_below=$(value outcome <"$scratch/below.yaml")
  dissipated=$(value dissipated_energy <"$scratch/above.yaml")
  if [ "$outcome_above" = failed ] && [ "$outcome_below" = arrested ]; then
    pass "$file: failed at 1.0001 x critical, arrested at 0.9999 x"
  else
    fail "$file: outcomes $outcome_above above / $outcome_below below the critical velocity"
  fi
  if awk -v a="$dissipated" -v b="$w" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9 * b) }'; then
    pass "$file: dissipated_energy $dissipated = energy_to_failure $w"
  else
    fail "$file: dissipated_energy $dissipated != energy_to_failure $w"
  fi

  "$tether" simulate "$file" --velocity "$above" --samples 500 \
    --history "$scratch/h.csv" --events "$scratch/e.csv" >/dev/null
  rows=$(($(wc -l <"$scratch/h.csv") - 1))
  missing=$(awk -F, 'NR == FNR { if (FNR > 1) seen[$1] = 1; next }
                     FNR > 1 && !($1 in seen) { n++ } END { print n + 0 }' "$scratch/h.csv" "$scratch/e.csv")
  if [ "$rows" -ge 500 ] && [ "$missing" -eq 0 ]; then
    pass "$file: history has $rows rows and every event instant"
  else
    fail "$file: history has $rows rows, $missing event instants missing"
  fi
done

# issue 26: `simulate --case NAME --velocity V` is the case (its forces and
# tensioned start) at snap velocity V: the same response as a copy of the
# file whose case gives V itself, and not the case's own velocity's
sed 's/{name: gust, snap_velocity: 15,/{name: gust, snap_velocity: 5,/' problems/kite-100kw.yaml \
  >"$scratch/gust-5.yaml"
"$tether" simulate problems/kite-100kw.yaml --case gust --velocity 5 >"$scratch/override.out" 2>&1
override=$?
"$tether" simulate "$scratch/gust-5.yaml" --case gust >"$scratch/given.out" 2>&1
"$tether" simulate problems/kite-100kw.yaml --case gust >"$scratch/own.out" 2>&1
if [ "$override" -eq 0 ] && grep -q "^snap_velocity: 5$" "$scratch/override.out" &&
  grep -q "^initial_state: tensioned$" "$scratch/override.out" &&
  cmp -s "$scratch/override.out" "$scratch/given.out" &&
  ! cmp -s "$scratch/override.out" "$scratch/own.out"; then
  pass "simulate --case gust --velocity 5: the gust case (tensioned, 40 kN) at 5 m/s"
else
  fail "simulate --case gust --velocity 5: exit $override: $(head -c 300 "$scratch/override.out")"
fi

report
