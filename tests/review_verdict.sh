#!/usr/bin/env bash
# review_verdict.sh TETHER: the review's one verdict, on every path.
#  - the main job's optimum: PASS, on the review's first line, in its
#    Verdict section and on standard output (verdict: PASS, failed: 0),
#    with a row per case and model: the exact model and the lumped-mass
#    model at the file's damping and at the band's high end;
#  - a load case only the massless model arrests (a 70 m/s brake under the working traction: the
#    lumped critical velocity is about 59 m/s): FAIL, the failing check
#    named first (the case, by the lumped-mass model) with what would make
#    it pass, its exact row still pass, its lumped value the one
#    `critical --model lumped` gives for that case;
#  - an arrest probability limit the Monte Carlo misses (0.99999 against
#    0.9992 [0.9984, 0.9996]): FAIL naming the scatter; one inside the
#    95 % interval (0.999): NOT ESTABLISHED, and nothing fails;
#  - max_broken_primaries: a survived gust that breaks 2 primaries of the
#    starting design FAILS with max_broken_primaries: 1; its slack snap,
#    22 primaries broken and no limit set, is a warning;
#  - an infeasible truth-steered job: its exit status, stderr, optimize.md's
#    constraint table (judged by the lumped-mass model), the review's
#    table and its verdict agree;
#  - standard output, the first line and the Verdict section agree.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
value() { awk -v k="$1:" '$1 == k { sub(/^[^:]*: /, ""); print; exit }' "$2"; }
# row FILE REQUIREMENT MODEL COLUMN: a cell of the requirements table
row() {
  awk -F'|' -v req="$2" -v model="$3" -v col="$4" '{ r = $2; m = $3; gsub(/^ +| +$/, "", r)
    gsub(/^ +| +$/, "", m) } r == req && m == model { v = $(col + 2); gsub(/^ +| +$/, "", v)
    print v; exit }' "$1"
}
optimum=results/kite-100kw/optimum.yaml

# review NAME FILE: reviews FILE into $scratch/NAME, its summary in NAME.out
review() {
  "$tether" review "$2" --out "$scratch/$1" >"$scratch/$1.out" 2>"$scratch/$1.err"
}
# agree NAME VERDICT: stdout, the first line and the Verdict section say VERDICT
agree() {
  local md=$scratch/$1/review.md
  if [ "$(value verdict "$scratch/$1.out")" = "$2" ] &&
    head -1 "$md" | grep -q ": $2\$" && grep -q "^Verdict: $2\. " "$md"; then
    pass "$1: $2 on stdout, on the first line and in the Verdict section"
  else
    fail "$1: expected $2: stdout '$(value verdict "$scratch/$1.out")', first line '$(head -1 "$md")'"
  fi
}

# --- PASS: the main job's optimum ------------------------------------------------
review pass "$optimum"
agree pass PASS
[ "$(value failed "$scratch/pass.out")" = 0 ] && [ "$(value not_established "$scratch/pass.out")" = 0 ] &&
  pass "pass: 0 failed, 0 not established" || fail "pass: $(cat "$scratch/pass.out")"
md=$scratch/pass/review.md
for model in "exact model" "lumped-mass model, the file's damping (band low end)" \
  "lumped-mass model, band high end"; do
  for case in "load case snap-25 (slack)" "load case gust (tensioned)" "load case winch-brake (tensioned)"; do
    result=$(row "$md" "$case" "$model" 6)
    [ "$result" = pass ] || fail "pass: $case by $model: '$result'"
  done
done
[ "$failed" = 0 ] && pass "pass: every case has a passing row by the exact and the lumped model at both damping settings"

# --- FAIL: a load case only the massless model arrests -----------------------------
# (TETHER_TEST_LIGHT, the sanitizer build: this and the missed scatter
# limit are left out; the paths they take are the passing ones')
if [ -z "${TETHER_TEST_LIGHT:-}" ]; then
sed 's/^- {name: winch-brake, snap_velocity: 8, initial_state: tensioned}/&\n- {name: hard-gust, snap_velocity: 70, initial_state: tensioned}/' \
  "$optimum" >"$scratch/hard.yaml"
grep -q hard-gust "$scratch/hard.yaml" || fail "setup: the hard-gust case was not added"
review hard "$scratch/hard.yaml"
agree hard FAIL
md=$scratch/hard/review.md
first=$(grep -m1 '^FAIL: ' "$md")
case "$first" in
  *"hard-gust"* | *arrest_all_load_cases*) pass "hard: the first failing check names the case or its requirement: ${first:0:120}" ;;
  *) fail "hard: first failing check: $first" ;;
esac
if grep -q '^FAIL: load case hard-gust (tensioned) by the lumped-mass model, .*breaks the tether.* To pass: ' "$md"; then
  pass "hard: the verdict names the case, the model and what would make it pass"
else
  fail "hard: no FAIL line for hard-gust by the lumped-mass model"
fi
case "$(row "$md" "load case hard-gust (tensioned)" "exact model" 6)" in
  pass | warning) pass "hard: the exact model arrests it (its row passes, or warns of damage)" ;;
  *) fail "hard: exact row $(row "$md" "load case hard-gust (tensioned)" "exact model" 6)" ;;
esac
lumped=$(row "$md" "load case hard-gust (tensioned)" "lumped-mass model, the file's damping (band low end)" 3)
"$tether" critical "$scratch/hard.yaml" --model lumped >"$scratch/hard-critical" 2>/dev/null
independent=$(awk '$0 == "  hard-gust:" { c = 1 } c && $1 == "critical_velocity:" { printf "%.6g", $2; exit }' "$scratch/hard-critical")
if [ -n "$lumped" ] && [ "$lumped" = "$independent" ] && awk -v v="$lumped" 'BEGIN { exit !(v < 70) }'; then
  pass "hard: its lumped critical velocity $lumped m/s is critical --model lumped's, below the 70 m/s snap"
else
  fail "hard: review '$lumped', critical --model lumped '$independent'"
fi
[ "$(row "$md" "arrest_all_load_cases" "lumped-mass model" 6)" = FAIL ] &&
  pass "hard: arrest_all_load_cases fails by the lumped-mass model" || fail "hard: arrest_all_load_cases row"
value first "$scratch/hard.out" | grep -q "lumped-mass model" &&
  pass "hard: stdout's first failing check names the lumped-mass model" || fail "hard: first: $(value first "$scratch/hard.out")"

# --- the scatter: a missed limit, and one inside the interval ---------------------
sed 's/^    arrest_all_load_cases: true/&\n    arrest_probability_min: 0.99999/' "$optimum" >"$scratch/scatter.yaml"
review scatter "$scratch/scatter.yaml"
agree scatter FAIL
grep -q '^FAIL: system snap (slack), under scatter by the Monte Carlo, 10000 realisations, exact model: arrested with probability 0.9992' \
  "$scratch/scatter/review.md" && pass "scatter: the Monte Carlo's arrest probability fails its limit" ||
  fail "scatter: no FAIL line for the Monte Carlo"
fi
sed 's/^    arrest_all_load_cases: true/&\n    arrest_probability_min: 0.999/' "$optimum" >"$scratch/straddle.yaml"
review straddle "$scratch/straddle.yaml"
agree straddle "NOT ESTABLISHED"
[ "$(value failed "$scratch/straddle.out")" = 0 ] &&
  grep -q '^NOT ESTABLISHED: .*straddles arrest_probability_min 0.999.*more realisations' "$scratch/straddle/review.md" &&
  pass "straddle: nothing fails; the interval straddling the limit is named, with more samples as the fix" ||
  fail "straddle: $(grep -m1 '^NOT ESTABLISHED' "$scratch/straddle/review.md")"

# --- damage: max_broken_primaries ---------------------------------------------------
# (the starting design: its snap-25 breaks 22 primaries, its gust 2)
start=problems/kite-100kw.yaml
sed 's/^  - {name: gust, snap_velocity: 15, airborne_force: 40000, initial_state: tensioned}/  - {name: gust, snap_velocity: 15, airborne_force: 40000, initial_state: tensioned, max_broken_primaries: 1}/' \
  "$start" >"$scratch/damage.yaml"
review damage "$scratch/damage.yaml"
md=$scratch/damage/review.md
[ "$(row "$md" "load case gust (tensioned)" "exact model" 6)" = FAIL ] &&
  grep -q '^FAIL: load case gust (tensioned) by the exact model: a survived snap breaks 2 primaries, more than its max_broken_primaries 1' \
    "$md" && pass "damage: with max_broken_primaries: 1 the gust (2 primaries broken) FAILS, named" ||
  fail "damage: $(grep -m1 'gust (tensioned) by the exact' "$md")"
result=$(row "$md" "load case snap-25 (slack)" "exact model" 6)
broken=$(row "$md" "load case snap-25 (slack)" "exact model" 7)
[ "$result" = warning ] && [ "$broken" = "22 of 100" ] &&
  grep -q '^warning: load case snap-25 (slack) by the exact model: a survived snap breaks 22 of 100 primaries' "$md" &&
  pass "damage: snap-25 breaks 22 of 100 primaries and sets no max_broken_primaries: a warning" ||
  fail "damage: snap-25 row '$result' '$broken'"

# --- the infeasible truth-steered job: stderr, optimize.md, the table and the verdict agree
# (a small glass tether asked for a 40 m/s critical velocity: the lumped
# model gives about 8 m/s)
sed -e 's/^design:/design:\n  truth_model: lumped/' \
  -e 's/^    strength_ratio_min: 1.2/    strength_ratio_min: 1.2\n    critical_velocity_min: 40/' \
  -e 's/^name: alloc-small/name: steered-infeasible/' tests/data/alloc/small.yaml >"$scratch/steered.yaml"
echo "job: optimize" >>"$scratch/steered.yaml"
(cd "$scratch" && "$tether" run steered.yaml >steered-run.out 2>steered-run.err)
code=$?
folder=$scratch/results/steered-infeasible
md=$folder/review/review.md
judged=$(awk -F'|' '{ c = $2; gsub(/ /, "", c) } c == "critical_velocity_min" { print $3 "|" $5; exit }' "$folder/optimize.md")
table=$(row "$md" critical_velocity_min "lumped-mass model" 3)
result=$(row "$md" critical_velocity_min "lumped-mass model" 6)
if [ "$code" -eq 1 ] && grep -q "truth-steered search" "$scratch/steered-run.err" &&
  [ "$(value verdict "$scratch/steered-run.out")" = FAIL ] && [ "$result" = FAIL ] &&
  [ "$judged" = " lumped-mass model | $table " ] &&
  grep -q "^FAIL: critical_velocity_min by the lumped-mass model: critical_velocity is $table m/s against at least 40" "$md" &&
  grep -q "^FAIL: the optimization job by the optimizer's own checks: the job ended infeasible" "$md"; then
  pass "steered infeasible: exit 1, stderr, optimize.md ($judged), the table and the verdict agree: FAIL by the lumped-mass model at $table m/s"
else
  fail "steered infeasible: exit $code, optimize.md '$judged', table '$table' '$result', stderr $(head -c 300 "$scratch/steered-run.err")"
fi

report
