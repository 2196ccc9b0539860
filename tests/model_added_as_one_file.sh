#!/usr/bin/env bash
# model_added_as_one_file.sh SOURCE_DIR: a model is one file plus one line.
#
# Copies the source tree, adds tests/data/model/spring.c (a brittle linear
# spring: the chain's first stage breaking at its first break force, whose
# response is known in closed form) as src/spring.c and the one line
# X(spring) to the table of src/model.c, and nothing else; builds the copy
# and runs simulate, critical, compare, bench and review with the new
# model, checking its numbers against the closed form computed here:
#   K = stiffness_first_stage, F1 = first_break_force (tether check and
#   capacity), mu = m M / (m + M), Feff = (M F1a + m F2a) / (m + M) (the forces pull the masses apart),
#   u_c = sqrt((F1^2 - 2 Feff F1) / (K mu)) from just taut,
#   an arrested snap at u peaks at K d_max, d_max = e + sqrt(e^2 + mu u^2 / K),
#   e = Feff / K.
set -uo pipefail
source_dir=$1
. "$source_dir/tests/lib.sh"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tree="$work/tree"
mkdir -p "$tree"
cp -r "$source_dir/CMakeLists.txt" "$source_dir/src" "$source_dir/tests" "$tree/"
cp "$source_dir/tests/data/model/spring.c" "$tree/src/spring.c"
# the one table line, after the last model's
awk '{ print } /^  X\(lumped\) / { print "  X(spring)               \\" }' \
  "$source_dir/src/model.c" >"$tree/src/model.c"
[ "$(diff "$source_dir/src/model.c" "$tree/src/model.c" | grep -c '^>')" -eq 1 ] &&
  pass "the copy differs from the tree by src/spring.c and one line of src/model.c" ||
  fail "the table line was not added once"

# a Debug build without the tests: the quickest to compile
if cmake -S "$tree" -B "$work/build" -DCMAKE_BUILD_TYPE=Debug -DBUILD_TESTING=OFF \
     -DTETHER_OPENMP=OFF >"$work/configure.log" 2>&1 &&
   cmake --build "$work/build" -j 2 --target tether >"$work/build.log" 2>&1; then
  pass "the copy with the new model builds"
else
  tail -20 "$work/configure.log" "$work/build.log"
  fail "the copy with the new model does not build"
  report; exit
fi
tether="$work/build/tether"

# a case with steady forces (Feff > 0) and a design section naming the
# new model as its truth model (the review's truth check)
problem="$work/spring-case.yaml"
sed -e 's/^  airborne_force: 0$/  airborne_force: 500/' -e 's/^  station_force: 0$/  station_force: 100/' \
  "$source_dir/problems/ha2021-n15.yaml" >"$problem"
cat >>"$problem" <<'EOF'
design:
  objective: energy_to_failure
  variables:
    slack_ratio: {min: 0.03, max: 0.5}
  constraints:
    elongation_max: 3.0
  truth_model: spring
EOF

value() { awk -v k="$1:" '$1 == k { print $2; exit }'; }
K=$("$tether" check "$problem" | value stiffness_first_stage)
F1=$("$tether" capacity "$problem" --model exact | value first_break_force)
closed() {
  python3 - "$K" "$F1" "$@" <<'EOF'
import math, sys
K, F1 = float(sys.argv[1]), float(sys.argv[2])
m, M, Fa, Fs = 10.5791, 500.0, 500.0, 100.0
mu = m * M / (m + M)
feff = (M * Fa + m * Fs) / (m + M)
what = sys.argv[3]
if what == "critical":
    print(repr(math.sqrt((F1 * F1 - 2 * feff * F1) / (K * mu))))
elif what == "peak":
    u = float(sys.argv[4]); e = feff / K
    print(repr(K * (e + math.sqrt(e * e + mu * u * u / K))))
EOF
}
near() { python3 -c "import sys; a, b = float(sys.argv[1]), float(sys.argv[2]); sys.exit(0 if abs(a - b) <= float(sys.argv[3]) * abs(b) else 1)" "$@"; }

uc_expected=$(closed critical)
out=$("$tether" critical "$problem" --model spring 2>"$work/err")
uc=$(printf '%s\n' "$out" | value critical_velocity)
[ -n "$uc" ] && near "$uc" "$uc_expected" 1e-12 &&
  pass "critical --model spring: $uc m/s, the closed form's $uc_expected" ||
  fail "critical --model spring: '$uc' against $uc_expected ($(cat "$work/err"))"

u=$(python3 -c "print(0.8 * $uc_expected)")
peak_expected=$(closed peak "$u")
out=$("$tether" simulate "$problem" --model spring --velocity "$u" \
  --history "$work/h.csv" --events "$work/e.csv" 2>"$work/err")
peak=$(printf '%s\n' "$out" | value peak_force)
printf '%s\n' "$out" | grep -q '^outcome: arrested$' && [ -n "$peak" ] &&
  near "$peak" "$peak_expected" 1e-12 &&
  pass "simulate --model spring at 0.8 u_c: arrested at $peak N, the closed form's $peak_expected" ||
  fail "simulate --model spring: $(printf '%s' "$out" | tr '\n' ' ') against $peak_expected ($(cat "$work/err"))"
hmax=$(awk -F, 'NR > 1 && $7 > m { m = $7 } END { print m }' "$work/h.csv")
head -1 "$work/h.csv" | grep -q '^t_s,x_m,X_m,v_mps,V_mps,elongation_m,force_N,stage$' &&
  near "$hmax" "$peak_expected" 1e-9 && grep -q ',arrest,' "$work/e.csv" &&
  pass "its history peaks at the closed form's force and its events end with arrest" ||
  fail "history/events: max force $hmax against $peak_expected; $(tail -1 "$work/e.csv")"
out=$("$tether" simulate "$problem" --model spring --velocity "$(python3 -c "print(1.01 * $uc_expected)")")
printf '%s\n' "$out" | grep -q '^outcome: failed$' &&
  pass "simulate --model spring at 1.01 u_c: failed" || fail "not failed above u_c: $out"

"$tether" compare "$problem" --model spring --out "$work/cmp" >/dev/null 2>"$work/err" &&
  head -1 "$work/cmp.csv" | grep -q 'outcome_spring' && [ "$(wc -l <"$work/cmp.csv")" -ge 2 ] &&
  pass "compare --model spring writes its columns ($(($(wc -l <"$work/cmp.csv") - 1)) rows)" ||
  fail "compare --model spring: $(cat "$work/err")"
col=$(head -1 "$work/cmp.csv" | tr ',' '\n' | grep -n '^critical_velocity_spring_mps$' | cut -d: -f1)
cmp_uc=$(awk -F, -v c="$col" 'NR == 2 { print $c }' "$work/cmp.csv")
[ -n "$col" ] && near "$cmp_uc" "$uc_expected" 1e-12 &&
  pass "compare's spring critical velocity is the closed form's" ||
  fail "compare's critical_velocity_spring_mps '$cmp_uc' against $uc_expected"

out=$("$tether" bench "$problem" --model spring --repeat 10 2>"$work/err")
printf '%s\n' "$out" | grep -q '^model: spring$' && printf '%s\n' "$out" | grep -q '^seconds_per_evaluation: ' &&
  pass "bench --model spring times it" || fail "bench --model spring: $out $(cat "$work/err")"

"$tether" review "$problem" --out "$work/review" >/dev/null 2>"$work/err"
code=$?
uc6=$(python3 -c "print('%.6g' % $uc_expected)")
[ "$code" -eq 0 ] && grep -q "$uc6" "$work/review/review.md" &&
  grep -q "The truth model of this study is the brittle spring model" "$work/review/review.md" &&
  ! grep -q "Lumped model settings" "$work/review/review.md" &&
  pass "review with truth_model: spring shows the spring's critical velocity ($uc6 m/s), by its name" ||
  fail "review: exit $code, $(cat "$work/err"); '$uc6' in review.md: $(grep -c "$uc6" "$work/review/review.md" 2>/dev/null)"

report
