#!/usr/bin/env bash
# cli_lumped.sh TETHER: the lumped-mass model from the command line.
#  - simulate --model lumped prints the summary keys and writes a history
#    with force_station_N and an event list whose break rows match
#    broken_primaries; its summary equals simulate's without --history;
#  - critical --model lumped states its relative tolerance, a snap 1 %
#    below it is arrested and one within 1 % above it fails;
#  - compare --model lumped names its columns _lumped; bench prints steps;
#  - the lumped: section: its keys are read (more segments change the
#    answer), bad values, unknown keys and a design.truth_model typo are
#    located errors (exit 2, no output), and so is a tether without mass;
#  - simulate names the discretisation it used (segments_per_element, and
#    segments_converged: false where auto's doubling stopped), which gives
#    what a fixed k gives, in every load case too; lumped_recheck's first
#    break, critical velocity and k are critical's for the optimum;
#  - optimize writes lumped_recheck, and with truth_model: lumped a
#    critical_velocity_min that only the massless model meets makes the
#    job infeasible.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
n15=problems/ha2021-n15.yaml

# simulate with history and events
"$tether" simulate "$n15" --model lumped --history "$scratch/h.csv" --events "$scratch/e.csv" \
  >"$scratch/sim.out"
code=$?
[ "$code" -eq 0 ] && pass "simulate --model lumped runs" || fail "simulate exit $code"
missing=""
for key in model snap_velocity outcome broken_primaries peak_force max_elongation end_time \
  dissipated_energy release_velocity; do
  grep -q "^$key: " "$scratch/sim.out" || missing="$missing $key"
done
[ -z "$missing" ] && pass "the summary keys" || fail "missing keys:$missing"
header=$(head -1 "$scratch/h.csv")
[ "$header" = "t_s,x_m,X_m,v_mps,V_mps,elongation_m,force_N,force_station_N,stage" ] &&
  pass "history header with force_station_N" || fail "history header: $header"
broken=$(awk '$1 == "broken_primaries:" { print $2 }' "$scratch/sim.out")
breaks=$(grep -c ',break,' "$scratch/e.csv")
[ "$broken" = "$breaks" ] && pass "one break row per broken primary ($breaks)" ||
  fail "break rows $breaks, broken_primaries $broken"
# issue 26: an event's force_N is the breaking element's tension (the
# primaries' 2000 N breaking load; the secondaries' and connectors' are
# higher), the tensions at the two ends beside it
eheader=$(head -1 "$scratch/e.csv")
[ "$eheader" = "t_s,kind,stage,elongation_m,velocity_mps,force_N,force_airborne_N,force_station_N" ] &&
  pass "events header with force_airborne_N,force_station_N" || fail "events header: $eheader"
awk -F, '$2 == "break" { n++; if ($6 != 2000) bad++; if ($7 != 2000) away++ }
  END { exit !(n > 0 && bad == 0 && away > 0) }' "$scratch/e.csv" &&
  pass "every break row's force_N is the primary's 2000 N breaking load, not the airborne end's tension" ||
  fail "break rows' force_N: $(awk -F, '$2 == "break" { print $6 "/" $7 }' "$scratch/e.csv" | head -5 | tr '\n' ' ')"
"$tether" simulate "$n15" --model lumped >"$scratch/plain.out"
cmp -s "$scratch/sim.out" "$scratch/plain.out" && pass "the summary does not depend on --history" ||
  fail "summary differs with --history"
# the history's last elongation is the summary's max elongation at failure
last=$(tail -1 "$scratch/h.csv" | cut -d, -f6)
maxe=$(awk '$1 == "max_elongation:" { print $2 }' "$scratch/sim.out")
awk -v a="$last" -v b="$maxe" 'BEGIN { exit !(a <= b * (1 + 1e-12) && a >= 0.9 * b) }' &&
  pass "the history ends near max_elongation ($last, $maxe)" || fail "history end $last, max $maxe"

# the discretisation simulate names after the summary: auto's k is one of
# 1, 2, 4, 8 and gives the summary the fixed k gives; k/2 disagrees with k
# (else auto would have kept k/2), and where auto says nothing more 2k
# agrees with k (outcome, broken primaries, peak force within 1 %);
# segments_converged: false where it stopped without two agreeing
summary_of() {
  grep -E '^(outcome|broken_primaries|peak_force|max_elongation|end_time|dissipated_energy|release_velocity):' "$1"
}
with_k() {
  sed "/^tether:/i lumped: {segments_per_element: $1}" "$n15" >"$scratch/sk$1.yaml"
  "$tether" simulate "$scratch/sk$1.yaml" --model lumped --velocity "$2" >"$3"
}
agree() {
  awk -v a="$1" -v b="$2" 'FNR == 1 { f++ } { v[f, $1] = $2 }
    END { p = v[1, "peak_force:"]; q = v[2, "peak_force:"]; m = p > q ? p : q
          exit !(v[1, "outcome:"] == v[2, "outcome:"] &&
                 v[1, "broken_primaries:"] == v[2, "broken_primaries:"] &&
                 (p - q <= 0.01 * m && q - p <= 0.01 * m)) }' "$1" "$2"
}
# (the top level's key: settings: holds the k asked for)
used_k() { awk '/^segments_per_element:/ { print $2 }' "$1"; }
ka=$(used_k "$scratch/plain.out")
[ "$ka" = 1 ] || [ "$ka" = 2 ] || [ "$ka" = 4 ] || [ "$ka" = 8 ] &&
  pass "simulate --model lumped names the k it used ($ka)" || fail "segments_per_element: '$ka'"
unconverged=0
# (TETHER_TEST_LIGHT, the fast tier: two of the four velocities, one of
# them unconverged; the budget error by critical only)
velocities="5.5 9 13 30"
[ -n "${TETHER_TEST_LIGHT:-}" ] && velocities="9 30"
for v in $velocities; do
  "$tether" simulate "$n15" --model lumped --velocity "$v" >"$scratch/a.out"
  k=$(used_k "$scratch/a.out")
  conv=$(awk '$1 == "segments_converged:" { print $2 }' "$scratch/a.out")
  [ "$conv" = false ] && unconverged=$((unconverged + 1))
  if [ "$k" != 1 ] && [ "$k" != 2 ] && [ "$k" != 4 ] && [ "$k" != 8 ]; then
    fail "$v m/s: segments_per_element '$k'"
    continue
  fi
  with_k "$k" "$v" "$scratch/k.out"
  kf=$(used_k "$scratch/k.out")
  if cmp -s <(summary_of "$scratch/a.out") <(summary_of "$scratch/k.out") && [ "$kf" = "$k" ] &&
    ! grep -q '^segments_converged:' "$scratch/k.out"; then
    pass "$v m/s: auto's k = $k gives the summary of a fixed $k (which names $kf, no segments_converged)"
  else
    fail "$v m/s: auto k $k, fixed names '$kf': $(diff <(summary_of "$scratch/a.out") <(summary_of "$scratch/k.out") | tr '\n' ' ')"
  fi
  if [ "$k" -gt 1 ]; then
    with_k $((k / 2)) "$v" "$scratch/half.out"
    ! agree "$scratch/half.out" "$scratch/k.out" && pass "$v m/s: $((k / 2)) disagrees with $k" ||
      fail "$v m/s: $((k / 2)) agrees with $k, auto should have kept $((k / 2))"
  fi
  if [ -z "$conv" ]; then
    if [ "$k" -lt 8 ]; then
      with_k $((2 * k)) "$v" "$scratch/double.out"
      agree "$scratch/k.out" "$scratch/double.out" && pass "$v m/s: converged: $((2 * k)) agrees with $k" ||
        fail "$v m/s: no segments_converged: false, yet $((2 * k)) disagrees with $k"
    else
      fail "$v m/s: k = 8, the finest, without segments_converged: false"
    fi
  elif [ "$conv" != false ]; then
    fail "$v m/s: segments_converged: '$conv'"
  fi
done
# at 5.5 and 9 m/s the bundled n15's doubling reaches 8 without two agreeing
[ "$unconverged" -gt 0 ] && pass "segments_converged: false where the doubling stopped ($unconverged of 4)" ||
  fail "no velocity of $velocities m/s stopped unconverged"
# every load case names its own k: auto's is the one --case NAME names,
# a fixed k is that k in every case; the massless models name none
small=tests/data/alloc/small.yaml
"$tether" simulate "$small" --model lumped >"$scratch/cases.out"
cases_ok=1
for name in snap gust; do
  kc=$(awk -v n="  $name:" '$0 == n { b = 1; next } /^  [^ ]/ { b = 0 }
    b && /^    segments_per_element:/ { print $2 }' "$scratch/cases.out")
  "$tether" simulate "$small" --model lumped --case "$name" >"$scratch/case.out"
  k1=$(used_k "$scratch/case.out")
  [ -n "$kc" ] && [ "$kc" = "$k1" ] || { cases_ok=0; fail "case $name: k '$kc' in load_cases, '$k1' with --case"; }
done
[ "$cases_ok" = 1 ] && pass "every load case names the k --case gives it"
sed '/^tether:/i lumped: {segments_per_element: 2}' "$small" >"$scratch/small-k2.yaml"
ks=$("$tether" simulate "$scratch/small-k2.yaml" --model lumped |
  awk '/^    segments_per_element:/ { print $2 }' | sort | uniq -c | awk '{ print $1 "x" $2 }')
[ "$ks" = 2x2 ] && pass "a fixed k is every load case's k" || fail "fixed 2 gives '$ks'"
none=$( { "$tether" simulate "$small" --model both; "$tether" simulate "$n15"; } | grep -c 'segments_')
[ "$none" = 0 ] && pass "exact and --model both name no discretisation" || fail "$none segments_ keys"

# critical: the bracket holds at 1 % either side
"$tether" critical "$n15" --model lumped >"$scratch/crit.out"
grep -q '^relative_tolerance: 0.001$' "$scratch/crit.out" && pass "critical states its tolerance" ||
  fail "no relative_tolerance"
uc=$(awk '$1 == "critical_velocity:" { print $2 }' "$scratch/crit.out")
below=$(awk -v u="$uc" 'BEGIN { printf "%.17g", 0.99 * u }')
"$tether" simulate "$n15" --model lumped --velocity "$below" | grep -q '^outcome: arrested$' &&
  pass "arrested 1 % below the lumped critical velocity ($uc)" || fail "not arrested at $below"
# the lowest failing snap lies within the bisection's tolerance above it
# (the outcome need not stay failed further up): one of ten 0.1 % steps fails
failed_above=0
for j in 1 2 3 4 5 6 7 8 9 10; do
  u=$(awk -v u="$uc" -v j="$j" 'BEGIN { printf "%.17g", u * (1 + 0.001 * j) }')
  if "$tether" simulate "$n15" --model lumped --velocity "$u" | grep -q '^outcome: failed$'; then
    failed_above=$u
    break
  fi
done
[ "$failed_above" != 0 ] && pass "failed within 1 % above it (at $failed_above)" ||
  fail "no failure within 1 % above $uc"

# compare and bench
"$tether" compare "$n15" --model lumped --out "$scratch/cmp" >/dev/null
head -1 "$scratch/cmp.csv" | grep -q 'outcome_lumped,outcome_match,broken_primaries_exact,broken_primaries_lumped' &&
  pass "compare --model lumped columns" || fail "compare header: $(head -1 "$scratch/cmp.csv")"
"$tether" bench "$n15" --model lumped --repeat 1 | grep -q '^steps: [1-9]' && pass "bench prints steps" ||
  fail "bench without steps"

# the lumped: section
sed '/^tether:/i lumped: {segments_per_element: 2, damping_ratio: 0.05, tolerance: 1e-4}' "$n15" \
  >"$scratch/k4.yaml"
a=$(awk '$1 == "critical_velocity:" { print $2 }' "$scratch/crit.out")
b=$("$tether" critical "$scratch/k4.yaml" --model lumped | awk '$1 == "critical_velocity:" { print $2 }')
[ -n "$b" ] && [ "$a" != "$b" ] && pass "the lumped: section is read ($a -> $b)" ||
  fail "lumped: section ignored ($a, $b)"
bad() {
  sed "/^tether:/i lumped: $1" "$n15" >"$scratch/bad.yaml"
  expect 2 "$2" "$tether" simulate "$scratch/bad.yaml" --model lumped
}
bad "{segments_per_element: 0}" 'bad.yaml:[0-9]+:[0-9]+: error: .*segments_per_element'
bad "{segments_per_element: 1.5}" 'bad.yaml:[0-9]+:[0-9]+: error: .*segments_per_element'
bad "{damping_ratio: 2}" 'bad.yaml:[0-9]+:[0-9]+: error: .*damping_ratio'
bad "{tolerance: 0}" 'bad.yaml:[0-9]+:[0-9]+: error: .*tolerance'
bad "{tolerance: .nan}" 'bad.yaml:[0-9]+:[0-9]+: error: .*tolerance'
bad "{segments: 2}" "bad.yaml:[0-9]+:[0-9]+: error: unknown key 'segments'.*segments_per_element"
expect 2 "large-slack.yaml:[0-9]+:[0-9]+: error: the lumped model needs the primaries' and secondaries' mass" \
  "$tether" critical problems/large-slack.yaml --model lumped
# a run that cannot meet its budget is a failed run (exit 1) that names the
# budget and what to change, not bad input: a tolerance below rounding
sed -e '/^tether:/i lumped: {tolerance: 1e-12}' -e 's/^  cells: 15/  cells: 1/' -e '/connector:/d' \
  "$n15" >"$scratch/budget.yaml"
expect 1 "budget.yaml: error: the lumped-mass model did not finish: the lumped model's step budget \(2e\+08 steps, 4e\+09 node and segment updates\) or its energy tolerance cannot be met for this design \(raise lumped.tolerance" \
  "$tether" critical "$scratch/budget.yaml" --model lumped
[ -z "${TETHER_TEST_LIGHT:-}" ] &&
  expect 1 "budget.yaml: error: the lumped-mass model did not finish: the lumped model's step budget" \
    "$tether" compare "$scratch/budget.yaml" --model lumped
# a truth model that cannot judge the optimum: the budget named, no relaxation offered
sed -e 's/^  constraints:/  truth_model: lumped\n  constraints:\n    critical_velocity_min: 5/' \
  -e '/^tether:/i lumped: {tolerance: 1e-12}' tests/data/alloc/small.yaml >"$scratch/truth-budget.yaml"
expect 1 "design.truth_model could not judge it" \
  "$tether" optimize "$scratch/truth-budget.yaml" --out "$scratch/truth-budget" --threads 1
grep -q "^  budget: the lumped model's step budget" "$scratch/truth-budget/optimize.yaml" &&
  ! grep -q "no design meets" "$scratch/stderr" &&
  pass "optimize.yaml names the truth model's budget, and no constraint is blamed" ||
  fail "truth-model budget: $(grep -A6 '^lumped_recheck' "$scratch/truth-budget/optimize.yaml")"
sed 's/^  truth_model: lumped/  truth_model: lumpy/' problems/kite-100kw.yaml >"$scratch/truth.yaml"
expect 2 "truth.yaml:[0-9]+:[0-9]+: error: 'design.truth_model' is 'lumpy'" "$tether" check "$scratch/truth.yaml"

# optimize: lumped_recheck, and truth_model: lumped judging critical_velocity_min
# (a small problem: cli_optimize already optimizes the kite, lumped re-check included)
"$tether" optimize tests/data/alloc/small.yaml --out "$scratch/opt" --threads 1 >/dev/null 2>&1
awk '/^lumped_recheck:/ { b = 1; next } /^[^ ]/ { b = 0 }
  b && $1 == "critical_velocity:" && $2 + 0 > 0 { ok = 1 } END { exit !ok }' "$scratch/opt/optimize.yaml" &&
  pass "optimize writes lumped_recheck, with its critical velocity" || fail "no lumped_recheck"
# lumped_recheck's first break, critical velocity and k are those critical
# --model lumped finds for the optimum (optimum.yaml, the same file), and
# the settings sit apart from the k used
recheck() {
  awk -v k="$1" '/^lumped_recheck:/ { b = 1; next } /^[^ ]/ { b = 0 }
    b && $1 == k ":" && /^  [^ ]/ { print $2 }' "$scratch/opt/optimize.yaml"
}
"$tether" critical "$scratch/opt/optimum.yaml" --model lumped >"$scratch/opt-crit.out"
top() { awk -v k="$1" '$1 == k ":" && /^[^ ]/ { print $2 }' "$scratch/opt-crit.out"; }
rc=$(recheck critical_velocity) rf=$(recheck first_break_velocity) rk=$(recheck segments_per_element)
if [ -n "$rf" ] && [ "$rc" = "$(top critical_velocity)" ] && [ "$rf" = "$(top first_break_velocity)" ] &&
  [ "$rk" = "$(top segments_per_element)" ] && { [ "$rk" = 1 ] || [ "$rk" = 2 ] || [ "$rk" = 4 ]; } &&
  [ "$(recheck segments_converged)" = "$(top segments_converged)" ] &&
  awk -v f="$rf" -v c="$rc" 'BEGIN { exit !(f > 0 && f <= c) }'; then
  pass "lumped_recheck: first break $rf <= critical $rc m/s with k = $rk, as critical finds them"
else
  fail "lumped_recheck $rf / $rc / k '$rk'; critical: $(tr '\n' ' ' <"$scratch/opt-crit.out")"
fi
grep -A2 '^lumped_recheck:' "$scratch/opt/optimize.yaml" | grep -q '^    segments_per_element: auto$' &&
  pass "lumped_recheck's settings: keep the k asked for (auto)" || fail "no settings: in lumped_recheck"
# the reliability kite's optimum has a lumped critical velocity of about 30 m/s:
# 100 m/s is met by the massless model (221 m/s), not by the lumped one
sed -e 's/^design:/design:\n  truth_model: lumped/' \
  -e 's/^    safety_factor: \(.*\)/    safety_factor: \1\n    critical_velocity_min: 100/' \
  problems/kite-100kw-reliability.yaml >"$scratch/judged.yaml"
"$tether" optimize "$scratch/judged.yaml" --out "$scratch/judged" >/dev/null 2>&1
code=$?
status=$(awk '$1 == "status:" { print $2; exit }' "$scratch/judged/optimize.yaml")
met=$(awk '$1 == "critical_velocity_min_met:" { print $2 }' "$scratch/judged/optimize.yaml")
[ "$code" -eq 1 ] && [ "$status" = infeasible ] && [ "$met" = false ] &&
  pass "truth_model: lumped makes the job infeasible (exit $code, $status, met $met)" ||
  fail "truth_model: exit $code, status $status, met $met"
grep -q '^  truth_model: lumped$' "$scratch/judged/optimum.yaml" &&
  pass "optimum.yaml keeps truth_model" || fail "optimum.yaml lost truth_model"
report
