#!/usr/bin/env bash
# cli_optimize.sh TETHER: the optimization job from the command line.
#  - `tether optimize` writes optimum.yaml, optimize.yaml, history.csv and
#    optimize.md, whole, and exits 0;
#  - optimum.yaml loads, and `capacity`, `critical` and `simulate` on it
#    recompute what optimize.yaml reports;
#  - history.csv has one row per evaluation outside the profile scan, and
#    profile.csv one per cell count; the input's SHA-256 is right;
#  - the same file and seed give byte-identical optimum.yaml and history.csv;
#  - Ctrl-C (SIGINT) stops cleanly: status interrupted, files written, exit 1;
#  - a file without design: or job:, and an unwritable folder, are errors.
#  - `tether run` of an infeasible job reviews its least violating design,
#    and that review (handed the results in memory) is byte for byte the
#    one `tether review` writes reading optimize.yaml and profile.csv back.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# get FILE BLOCK KEY: the value of "  KEY:" inside the top-level "BLOCK:" (or
# a top-level key when BLOCK is "-")
get() {
  awk -v block="$2" -v key="$3" '
    /^[^ ]/ { current = $1; sub(":$", "", current) }
    block == "-" && $1 == key ":" && /^[^ ]/ { print $2; exit }
    block != "-" && current == block && $0 ~ "^  " key ":" { print $2; exit }' "$1"
}
same() { # same A B RELATIVE: numbers agree
  awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b;
    exit !(a != "" && b != "" && d <= r * s) }'
}

problem=tests/data/kite-massless.yaml
out=$scratch/run1
"$tether" optimize "$problem" --out "$out" >"$scratch/stdout" 2>"$scratch/stderr"
code=$?
if [ "$code" -eq 0 ] && [ ! -s "$scratch/stderr" ]; then pass "optimize exits 0, quiet on stderr when piped"; else fail "optimize exit $code: $(cat "$scratch/stderr")"; fi
for f in optimum.yaml optimize.yaml history.csv profile.csv optimize.md; do
  if [ -s "$out/$f" ]; then pass "$f written"; else fail "$f missing"; fi
done
if ls "$out"/*.tmp.* >/dev/null 2>&1; then fail "temporary files left"; else pass "no temporary files left"; fi
status=$(get "$out/optimize.yaml" - status)
[ "$status" = optimized ] && pass "status optimized" || fail "status $status"

opt=$out/optimum.yaml
if "$tether" check "$opt" >/dev/null; then pass "optimum.yaml loads"; else fail "optimum.yaml does not load"; fi
"$tether" capacity "$opt" --model exact >"$scratch/capacity"
for key in energy_to_failure mass length elongation_at_failure first_break_force ultimate_force; do
  reported=$(get "$out/optimize.yaml" design "$key")
  recomputed=$(get "$scratch/capacity" - "$key")
  if same "$recomputed" "$reported" 1e-12; then pass "capacity $key $recomputed = optimize.yaml"; else fail "capacity $key $recomputed != optimize.yaml $reported"; fi
done
reported=$(get "$out/optimize.yaml" design critical_velocity)
recomputed=$("$tether" critical "$opt" | awk '$1 == "critical_velocity:" { print $2 }')
if same "$recomputed" "$reported" 1e-12; then pass "critical $recomputed = optimize.yaml"; else fail "critical $recomputed != optimize.yaml $reported"; fi
above=$(awk -v u="$recomputed" 'BEGIN { printf "%.17g", 1.001 * u }')
"$tether" simulate "$opt" --velocity "$above" >"$scratch/simulate"
energy=$(get "$out/optimize.yaml" design energy_to_failure)
if [ "$(get "$scratch/simulate" - outcome)" = failed ] && same "$(get "$scratch/simulate" - dissipated_energy)" "$energy" 1e-9; then
  pass "simulate just above the critical velocity fails, dissipating energy_to_failure"
else
  fail "simulate on optimum.yaml: $(tr '\n' ' ' <"$scratch/simulate")"
fi
objective=$(get "$out/optimize.yaml" objective exact)
if same "$objective" "$energy" 1e-15; then pass "objective.exact = energy_to_failure"; else fail "objective.exact $objective != $energy"; fi

rows=$(($(wc -l <"$out/history.csv") - 1))
total=$(get "$out/optimize.yaml" evaluations total)
profiled=$(get "$out/optimize.yaml" profile evaluations)
total=$((total - profiled))
header=$(head -n 1 "$out/history.csv")
if [ "$rows" = "$total" ] && [ "$header" = "evaluation,model,cells,primary.length,primary.area,secondary.area,slack_ratio,energy_to_failure,mass,length,elongation_at_failure,first_break_force,strength_ratio,ultimate_force,tailoring_margin,feasible" ]; then
  pass "history.csv: $rows rows, one per evaluation, with the contract's columns"
else
  fail "history.csv: $rows rows for $total evaluations; header $header"
fi
sha=$(sha256sum "$problem" | cut -d' ' -f1)
[ "$(get "$out/optimize.yaml" - input_sha256)" = "$sha" ] && pass "input_sha256 matches sha256sum" || fail "input_sha256 differs from $sha"
[ "$(get "$out/optimize.yaml" - seed)" = 1 ] && pass "seed recorded" || fail "seed not recorded"

# (TETHER_TEST_LIGHT, the sanitizer build: the run above already took
# this code path under the sanitizers; the Release builds check the bytes)
if [ -z "${TETHER_TEST_LIGHT:-}" ]; then
  "$tether" optimize "$problem" --out "$scratch/run2" >/dev/null
  if cmp -s "$out/optimum.yaml" "$scratch/run2/optimum.yaml" && cmp -s "$out/history.csv" "$scratch/run2/history.csv"; then
    pass "a second run gives byte-identical optimum.yaml and history.csv"
  else
    fail "a second run differs"
  fi
fi

# On a terminal the job shows its progress on stderr (script gives it one)
if command -v script >/dev/null; then
  sed 's/max_evaluations: 20000/max_evaluations: 200000/; s/relative_tolerance: 1.0e-6/relative_tolerance: 1.0e-13/' \
    "$problem" >"$scratch/slow.yaml"
  # (killed after 5 s: the progress is what is looked at)
  script -qec "timeout -s KILL 5 $tether optimize $scratch/slow.yaml --out $scratch/tty" \
    "$scratch/typescript" >/dev/null 2>&1
  if tr '\r' '\n' <"$scratch/typescript" | grep -Eq '^(profile|global|local) +[0-9]+ evaluations .* best feasible'; then
    pass "progress is shown on a terminal"
  else
    fail "no progress line on a terminal"
  fi
fi

# Ctrl-C: a long job, interrupted
sed 's/max_evaluations: 20000/max_evaluations: 50000000/; s/relative_tolerance: 1.0e-6/relative_tolerance: 1.0e-13/' \
  "$problem" >"$scratch/long.yaml"
timeout --preserve-status -s INT 1 "$tether" optimize "$scratch/long.yaml" --out "$scratch/long" >/dev/null 2>"$scratch/stderr"
code=$?
if [ "$code" -eq 1 ] && [ "$(get "$scratch/long/optimize.yaml" - status)" = interrupted ] &&
  "$tether" check "$scratch/long/optimum.yaml" >/dev/null && grep -q interrupted "$scratch/stderr"; then
  pass "SIGINT: exit 1, status interrupted, the best design so far written and loadable"
else
  fail "SIGINT: exit $code, status $(get "$scratch/long/optimize.yaml" - status)"
fi
# issue 16, item 8: SIGTERM (what timeout and schedulers send) and SIGHUP
# stop a job as Ctrl-C does: its best design kept, no temporary file
for sig in TERM HUP; do
  rm -rf "$scratch/long-$sig"
  timeout --preserve-status -s "$sig" 1 "$tether" optimize "$scratch/long.yaml" --out "$scratch/long-$sig" >/dev/null 2>"$scratch/stderr"
  code=$?
  if [ "$code" -eq 1 ] && [ "$(get "$scratch/long-$sig/optimize.yaml" - status)" = interrupted ] &&
    "$tether" check "$scratch/long-$sig/optimum.yaml" >/dev/null && ! ls "$scratch/long-$sig" | grep -q '\.tmp\.'; then
    pass "SIG$sig: exit 1, status interrupted, the best design so far written, no temporary file"
  else
    fail "SIG$sig: exit $code, status $(get "$scratch/long-$sig/optimize.yaml" - status)"
  fi
done

expect 2 "no design: section" "$tether" optimize tests/data/good/material.yaml --out "$scratch/none"
[ -e "$scratch/none" ] && fail "a folder was made for a bad input" || pass "no folder made for a bad input"
expect 2 "has no 'job:' key" "$tether" run tests/data/good/material.yaml
expect 2 "unknown option" "$tether" run "$problem" --out x
expect 1 "cannot" "$tether" optimize tests/data/good/optimize-slack.yaml --out /proc/forbidden/out
expect 0 "" "$tether" optimize tests/data/good/optimize-slack.yaml --out "$scratch/slack"
# `tether run` does what job: says, into results/<name>/ below the working folder
cp tests/data/good/optimize-slack.yaml "$scratch/"
(cd "$scratch" && "$tether" run optimize-slack.yaml >/dev/null 2>&1)
if [ -s "$scratch/results/optimize-slack/optimum.yaml" ]; then pass "run with job: optimize writes results/<name>/"; else fail "run wrote no results/optimize-slack/"; fi

# An infeasible job says what would make it feasible, and `tether run`
# still reviews its least violating design, marked infeasible
mkdir -p "$scratch/tight"
sed 's/mass_max: 20$/mass_max: 12/' "$problem" >"$scratch/tight/kite-tight.yaml"
(cd "$scratch/tight" && "$tether" run kite-tight.yaml >/dev/null 2>"$scratch/tight/stderr")
code=$?
tight=$scratch/tight/results/kite-100kw
if [ "$code" -eq 1 ] && [ "$(get "$tight/optimize.yaml" - status)" = infeasible ] &&
  grep -q "the lightest feasible tether weighs" "$tight/optimize.md" &&
  grep -q "the lightest feasible tether weighs" "$scratch/tight/stderr" &&
  grep -q "INFEASIBLE" "$tight/review/review.md" &&
  grep -q "^| the optimization job | optimizer.s own checks | status | infeasible | optimized | - | FAIL |" "$tight/review/review.md" &&
  head -1 "$tight/review/review.md" | grep -q ": FAIL$" &&
  grep -q "^What would make it feasible: .*the lightest feasible tether weighs" "$tight/review/review.md" &&
  grep -q "^| cells | 100 | " "$tight/review/review.md"; then
  pass "infeasible: exit 1, the lightest feasible mass in optimize.md and on stderr, the review marks it (job status, what would make it feasible, the starting design)"
else
  fail "infeasible: exit $code, status $(get "$tight/optimize.yaml" - status)"
fi
# `tether run` hands its results to the review in memory; `tether review`
# reads them back from optimize.yaml and profile.csv: the same review
(cd "$scratch/tight" && "$tether" review results/kite-100kw/optimum.yaml --out review-read >/dev/null 2>&1)
if diff -r "$scratch/tight/review-read" "$tight/review" >"$scratch/tight/review.diff" 2>&1; then
  pass "the review read back from the job's files is the one run handed in memory, byte for byte"
else
  fail "the review read back differs from run's: $(head -5 "$scratch/tight/review.diff")"
fi
lightest=$(awk '/without_mass_max:/ { m = 1 } m && $1 == "best_value:" { print $2; exit }' "$tight/optimize.yaml")
sed "s/mass_max: 20\$/mass_max: $lightest/" "$problem" >"$scratch/tight/at.yaml"
"$tether" optimize "$scratch/tight/at.yaml" --out "$scratch/tight/at" >/dev/null 2>&1
if [ "$(get "$scratch/tight/at/optimize.yaml" - status)" = optimized ]; then
  pass "at the reported lightest mass, $lightest kg, the job is feasible"
else
  fail "at the reported lightest mass, $lightest kg: $(get "$scratch/tight/at/optimize.yaml" - status)"
fi
"$tether" review "$scratch/tight/at/optimum.yaml" --out "$scratch/tight/at/review" >/dev/null 2>&1
if grep -q 'id="figure-profile"' "$scratch/tight/at/review/review.html" &&
  [ -s "$scratch/tight/at/review/profile.svg" ] &&
  grep -Eq '^\| [0-9]+( \(reviewed\))? \| [0-9.]+ \| [0-9.]+ \| ([-+][0-9.]+ %|0 % \(equal\)|< 0\.01 % \([-+][0-9.e+-]+ relative\)) \|$' "$scratch/tight/at/review/review.md"; then
  pass "the review of an optimum.yaml shows the profile.csv beside it, with what other counts cost"
else
  fail "no profile figure in the review"
fi

# `tether run` on the print jobs gives what the command itself prints
for job in capacity simulate critical; do
  sed "s/^job: optimize/job: $job/" "$problem" >"$scratch/job-$job.yaml"
  if "$tether" run "$scratch/job-$job.yaml" >"$scratch/run-$job.out" 2>&1 &&
    "$tether" "$job" "$scratch/job-$job.yaml" >"$scratch/cmd-$job.out" 2>&1 &&
    cmp -s "$scratch/run-$job.out" "$scratch/cmd-$job.out"; then
    pass "run with job: $job prints what tether $job prints"
  else
    fail "run with job: $job differs from tether $job: $(head -3 "$scratch/run-$job.out")"
  fi
done

# elongation_max_ratio: the elongation at failure over the unstretched
# length, honoured by the optimum; `check` on the optimum evaluates the
# design section's constraints on it
sed 's/    elongation_max: 100/    elongation_max_ratio: 0.15/' "$problem" >"$scratch/ratio.yaml"
"$tether" optimize "$scratch/ratio.yaml" --out "$scratch/ratio" >/dev/null 2>&1
ratio=$(awk '/^  elongation_max_ratio:/ { r = 1 } r && $1 == "value:" { print $2; exit }' "$scratch/ratio/optimize.yaml")
elong=$(awk '/^design:/ { d = 1 } d && $1 == "elongation_at_failure:" { print $2; exit }' "$scratch/ratio/optimize.yaml")
length=$(awk '/^design:/ { d = 1 } d && $1 == "length:" { print $2; exit }' "$scratch/ratio/optimize.yaml")
if [ "$(get "$scratch/ratio/optimize.yaml" - status)" = optimized ] &&
  awk -v r="$ratio" -v e="$elong" -v l="$length" 'BEGIN { exit !(r <= 0.15 * (1 + 1e-9) && r > 0.149 && (r - e / l) ^ 2 < 1e-24) }'; then
  pass "elongation_max_ratio 0.15: the optimum's ratio $ratio = $elong m / $length m, active"
else
  fail "elongation_max_ratio: ratio '$ratio', elongation '$elong', length '$length'"
fi
"$tether" check "$scratch/ratio/optimum.yaml" >"$scratch/ratio/check.out" 2>&1
checked=$(awk '/^  elongation_max_ratio:/ { r = 1 } r && $1 == "value:" { print $2; exit }' "$scratch/ratio/check.out")
if grep -q "^  feasible: true" "$scratch/ratio/check.out" && [ "$checked" = "$ratio" ]; then
  pass "check on the optimum: its design constraints feasible, the ratio as optimize reported"
else
  fail "check on the optimum: $(grep -A2 design_constraints "$scratch/ratio/check.out" | tr '\n' ' ')"
fi

# arrest_all_load_cases: the optimum arrests every load case, as critical
# says for each (a tensioned gust and a fast slack snap)
sed -e '/^load_cases:/,/^tether:/{/^tether:/!d}' -e 's/^job: optimize/load_cases:\n  - {name: gust, snap_velocity: 150, initial_state: tensioned}\n  - {name: snap, snap_velocity: 250}\njob: optimize/' \
  -e 's/    peak_force_max: 90000/    peak_force_max: 90000\n    arrest_all_load_cases: true/' "$problem" >"$scratch/cases.yaml"
"$tether" optimize "$scratch/cases.yaml" --out "$scratch/cases" >/dev/null 2>&1
"$tether" critical "$scratch/cases/optimum.yaml" >"$scratch/cases/critical.out" 2>&1
least=$(awk '$1 == "velocity_margin:" && c { if (m == "" || $2 < m) m = $2 } /^load_cases:/ { c = 1 } END { print m }' "$scratch/cases/critical.out")
reported=$(awk '/^  arrest_all_load_cases:/ { r = 1 } r && $1 == "value:" { print $2; exit }' "$scratch/cases/optimize.yaml")
if [ "$(get "$scratch/cases/optimize.yaml" - status)" = optimized ] &&
  awk -v a="$least" -v b="$reported" 'BEGIN { exit !(a >= 1 && (a - b) ^ 2 < 1e-20 * a * a) }'; then
  pass "arrest_all_load_cases: the optimum's least margin $least over the cases (critical) >= 1, as optimize.yaml says"
else
  fail "arrest_all_load_cases: least margin '$least', reported '$reported'"
fi

# critical_velocity_min concerns the response: it holds for the system's
# case and every load case, the least critical velocity of them
sed 's/    peak_force_max: 90000/    peak_force_max: 90000\n    critical_velocity_min: 150/' "$problem" >"$scratch/cv.yaml"
"$tether" check "$scratch/cv.yaml" >"$scratch/cv.check"
"$tether" critical "$scratch/cv.yaml" >"$scratch/cv.critical"
checked=$(awk '/^  critical_velocity_min:/ { r = 1 } r && $1 == "value:" { print $2; exit }' "$scratch/cv.check")
least=$(awk '$1 == "critical_velocity:" { if (m == "" || $2 < m) m = $2 } END { print m }' "$scratch/cv.critical")
[ -n "$checked" ] && [ "$checked" = "$least" ] &&
  pass "critical_velocity_min is judged on the least critical velocity over the system and its load cases ($least m/s)" ||
  fail "critical_velocity_min: check '$checked', least over the cases '$least'"

report
