#!/usr/bin/env bash
# cli_warnings.sh TETHER: values that are valid but implausible for a tether
# (plausibility.h).  One file per class under tests/data/warn/: each loads
# (exit 0), says its warning on stderr with file:line:column and the unit
# slip it probably was, and `check` lists it under `warnings:`; a bundled
# problem has none.  Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
dir=tests/data/warn
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# file | the warning it must give (a fixed string)
while IFS='|' read -r file expected; do
  [ -z "$file" ] && continue
  "$tether" check "$dir/$file" >"$scratch/out" 2>"$scratch/err"
  code=$?
  if [ "$code" -eq 0 ] && grep -qE "^$dir/$file:[0-9]+:[0-9]+: warning: " "$scratch/err" &&
    grep -qF -- "$expected" "$scratch/err" && grep -q "^warnings:" "$scratch/out" &&
    grep -qF -- "$expected" "$scratch/out"; then
    pass "$file: exit 0, located warning on stderr and under warnings: ($expected)"
  else
    fail "$file: exit $code; stderr: $(head -3 "$scratch/err" | tr '\n' ' ')"
  fi
done <<'CASES'
modulus_low.yaml|materials.fibre.modulus is 110 Pa, below 1 GPa, implausible for a tether material: did you mean 110 GPa = 1.1e+11?
modulus_high.yaml|materials.fibre.modulus is 1.1e+14 Pa, above 1 TPa, implausible for a tether material (the modulus is in Pa)
strength_low.yaml|materials.fibre.strength is 3000 Pa, below 1 MPa, implausible for a tether material: did you mean 3000 MPa = 3e+09?
strength_high.yaml|materials.fibre.strength is 2e+10 Pa, above 10 GPa, implausible for a tether material (the strength is in Pa)
density_low.yaml|materials.fibre.density is 0.975 kg/m^3, outside 500-10000 kg/m^3, implausible for a tether material: did you mean 0.975 g/cm^3 = 975?
density_high.yaml|materials.fibre.density is 97500 kg/m^3, outside 500-10000 kg/m^3, implausible for a tether material (the density is in kg/m^3)
area.yaml|tether.primary.area is 15 m^2, above 0.01 m^2 (a rope of 113 mm diameter): did you mean 15 mm^2 = 1.5e-05?
mass.yaml|the tether weighs 1.75 kg, 87.5 x the airborne mass of 0.02 kg (more than 10 x): check the areas (m^2), lengths (m) and densities (kg/m^3)
retardation_long.yaml|materials.fibre.retardation_time is 0.01 s, above 1e-4 s (a loss factor above 1 at the 1e4 rad/s of a snap), implausible for a tether material: did you mean 0.01 ms = 1e-05?
dynamic_below.yaml|materials.fibre.dynamic_modulus is 1.1e+11 Pa, below its modulus 1.33e+11 Pa: the high-rate modulus of a fibre is at least its static one (are the two swapped?)
element_retardation_long.yaml|tether.primary.retardation_time is 0.5 s, above 1e-4 s (a loss factor above 1 at the 1e4 rad/s of a snap), implausible for a tether material: did you mean 0.5 us = 5e-07?
element_retardation_long.yaml|tether.primary.dynamic_axial_rigidity is 1.5e+07 N, below its axial_rigidity 1.8e+07 N: the high-rate stiffness of a fibre is at least its static one (are the two swapped?)
strain_low.yaml|materials.fibre breaks at a strain of 0.273 % (strength / modulus = 0.00273), below 1 %: tether fibres break at 2-6 %
element_strain_high.yaml|tether.primary breaks at a strain of 2e+03 % (breaking_load / axial_rigidity = 20), above 10 %: tether fibres break at 2-6 %
CASES
# issue 26: a warning that explains an error comes before it (a modulus in
# GPa makes the tether untailored): exit 2, the warning, then the error
untailored=$dir/modulus_gpa_untailored.yaml
for cmd in check capacity review; do
  "$tether" $cmd "$untailored" >"$scratch/out" 2>"$scratch/err"
  code=$?
  warning_line=$(grep -n "^$untailored:5:3: warning: materials.uhmwpe.modulus is 100 Pa, below 1 GPa, implausible for a tether material: did you mean 100 GPa = 1e+11?" "$scratch/err" | cut -d: -f1)
  error_line=$(grep -n "^$untailored:[0-9]*:[0-9]*: error: not a tailored tether.*the primary breaks at a strain of 3e+09 %.*for a unit slip first$" "$scratch/err" | cut -d: -f1)
  if [ "$code" -eq 2 ] && [ -n "$warning_line" ] && [ -n "$error_line" ] &&
    [ "$warning_line" -lt "$error_line" ] && [ ! -s "$scratch/out" ]; then
    pass "$cmd $untailored: exit 2, the GPa warning (line $warning_line) before the tailoring error (line $error_line)"
  else
    fail "$cmd $untailored: exit $code; stderr: $(cat "$scratch/err")"
  fi
done
# every command says them (here capacity), and a bundled problem has none
"$tether" capacity "$dir/area.yaml" >/dev/null 2>"$scratch/err"
[ "$?" -eq 0 ] && grep -q "warning: tether.primary.area is 15 m^2" "$scratch/err" &&
  pass "capacity says the warnings too, at exit 0" || fail "capacity: no warning"
"$tether" check problems/kite-100kw.yaml >"$scratch/out" 2>"$scratch/err"
[ ! -s "$scratch/err" ] && grep -q "^warnings: \[\]" "$scratch/out" &&
  pass "the bundled kite has no warning (warnings: [])" || fail "the bundled kite warns: $(cat "$scratch/err")"
# issue 16, item 12: the approximate model alone, outside its validated
# domain and off there, says so with the exact model's answer; inside it,
# or outside but right (the bundled kite's optimum, slack ratio over 10 %,
# agrees to 1e-9), it says nothing
for cmd in "critical problems/large-slack.yaml --model approx" "simulate problems/large-slack.yaml --model approx --velocity 5"; do
  # shellcheck disable=SC2086
  "$tether" $cmd >/dev/null 2>"$scratch/err"
  code=$?
  if [ "$code" -eq 0 ] && grep -Eq "large-slack.yaml: warning: this tether lies outside the approximate model's validated domain \(slack ratio 20 % against at most 10 %, steady traction 0.6 x P_p.*against the exact model's 4.735[0-9]* m/s \(\+45.4 %\): use --model exact" "$scratch/err"; then
    pass "$cmd: exit 0 and the warning, with the exact model's critical velocity"
  else
    fail "$cmd: exit $code, $(cat "$scratch/err")"
  fi
done
for cmd in "critical problems/ha2021-n15.yaml --model approx" "critical results/kite-100kw/optimum.yaml --model approx" "critical problems/large-slack.yaml --model exact" "critical problems/large-slack.yaml --model both"; do
  # shellcheck disable=SC2086
  "$tether" $cmd >/dev/null 2>"$scratch/err"
  [ ! -s "$scratch/err" ] && pass "$cmd: no warning" || fail "$cmd warns: $(cat "$scratch/err")"
done
# and the review says it by the same domain and the same 2 %: off for
# large-slack, right for the kite's optimum, inside for ha2021-n15
"$tether" review problems/large-slack.yaml --out "$scratch/review-slack" >/dev/null
"$tether" review results/kite-100kw/optimum.yaml --out "$scratch/review-kite" >/dev/null
"$tether" review problems/ha2021-n15.yaml --out "$scratch/review-n15" >/dev/null
if grep -q "This tether lies outside the approximate model's validated domain (slack ratio 20 % against at most 10 %, steady traction 0.6 x P_p against at most 0.667), and here the model is off: trust the exact model" "$scratch/review-slack/review.md" &&
  grep -q "lies outside the approximate model's validated domain (slack ratio 17.8 %.*for this design the two models agree" "$scratch/review-kite/review.md" &&
  grep -q "this design lies inside that domain" "$scratch/review-n15/review.md" &&
  ! grep -q "validated domain (slack" "$scratch/review-n15/review.md"; then
  pass "the review names the validated domain: off for large-slack, agreeing for the kite's optimum, inside for ha2021-n15"
else
  fail "review's domain sentences: $(grep -h "validated" "$scratch"/review-*/review.md | head -c 600)"
fi
report
