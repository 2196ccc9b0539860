#!/usr/bin/env bash
# cli_reliability_lumped.sh TETHER: `tether reliability --model lumped` and
# the reliability: section's `model:` key.
#  - a lumped run prints and writes model: lumped with the lumped: settings,
#    the note of which quantities are whose, and load_cases: with every
#    case's arrest_probability and its interval; reliability.csv names its
#    model's columns (critical_velocity_lumped, outcome_lumped, one
#    <case>_lumped per load case), one row per realisation;
#  - `model: lumped` in the file does the same, and --model exact overrides
#    it: the exact run's reliability.csv, model: exact, no load_cases;
#  - at Weibull modulus 1000 (every strength within about 0.3 % of its
#    mean) the realisations' lumped critical velocities lie within 1 % of
#    `tether critical --model lumped` on the nominal tether, and every load
#    case that critical gives a margin far from 1 is arrested (margin above
#    1.05) or failed (below 0.95) in every realisation;
#  - Ctrl-C inside a lumped block stops it at the next realisation (exit 1,
#    status interrupted, nothing of the block kept); --resume then writes
#    the uninterrupted run's files;
#  - a bad model: in the file is a located error, a bad --model a usage
#    error (exit 2, no folder made), and so is a tether without mass.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# a 1-cell glass tether: a lumped critical velocity costs milliseconds
problem=$scratch/one.yaml
cp tests/data/good/reliability-lumped.yaml "$problem"
"$tether" reliability "$problem" --model lumped --out "$scratch/lumped" >"$scratch/lumped.out" 2>"$scratch/lumped.err"
code=$?
missing=""
for key in "model: lumped" "settings:" "  segments_per_element: 1" "model_note: " "load_cases:" \
  "  snap:" "  slow:" "  gust:" "  fast:" "    arrest_probability: " "    low: " "    high: "; do
  grep -q "^$key" "$scratch/lumped.out" && grep -q "^$key" "$scratch/lumped/reliability.yaml" ||
    missing="$missing '$key'"
done
if [ "$code" -eq 0 ] && [ -z "$missing" ]; then
  pass "--model lumped: model, settings, model_note and load_cases printed and in reliability.yaml"
else
  fail "--model lumped: exit $code, missing:$missing $(head -c 300 "$scratch/lumped.err")"
fi
header=$(head -1 "$scratch/lumped/reliability.csv")
rows=$(($(wc -l <"$scratch/lumped/reliability.csv") - 1))
[ "$header" = "index,energy_to_failure,elongation_at_failure,first_break_force,critical_velocity_lumped,outcome_lumped,full_progression,failure_stage,failed_by,tailored,snap_lumped,slow_lumped,gust_lumped,fast_lumped" ] &&
  [ "$rows" = 200 ] && pass "reliability.csv: the model's columns and one per load case, 200 rows" ||
  fail "reliability.csv: $rows rows, header $header"
# the system's case and the slack case at the same velocity agree in every
# row; the slow case is arrested wherever the system's is
awk -F, 'NR > 1 && ($6 != $11 || ($6 == "arrested" && $12 != "arrested")) { bad++ }
  END { exit bad > 0 }' "$scratch/lumped/reliability.csv" &&
  pass "per row: the load case at the system's snap has its verdict, the slower one arrests where it does" ||
  fail "per-row verdicts disagree"
# the file's model: lumped, and --model exact over it
sed 's/seed: 7}/seed: 7, model: lumped}/' "$problem" >"$scratch/file-lumped.yaml"
"$tether" reliability "$scratch/file-lumped.yaml" --out "$scratch/file" >/dev/null 2>&1
"$tether" reliability "$scratch/file-lumped.yaml" --model exact --out "$scratch/over" >"$scratch/over.out" 2>&1
"$tether" reliability "$problem" --out "$scratch/exact" >/dev/null 2>&1
if cmp -s "$scratch/file/reliability.csv" "$scratch/lumped/reliability.csv" &&
  grep -q "^model: lumped" "$scratch/file/reliability.yaml" &&
  cmp -s "$scratch/over/reliability.csv" "$scratch/exact/reliability.csv" &&
  grep -q "^model: exact" "$scratch/over.out" && ! grep -q "^load_cases:" "$scratch/over.out"; then
  pass "the file's model: lumped gives --model lumped's realisations; --model exact overrides it"
else
  fail "model: lumped in the file, or --model exact over it, differs"
fi
# nearly no scatter: the lumped Monte Carlo against tether critical --model lumped
sed 's/weibull_modulus: 20, samples: 200/weibull_modulus: 1000, samples: 50/' "$problem" >"$scratch/tight.yaml"
"$tether" reliability "$scratch/tight.yaml" --model lumped --out "$scratch/tight" >/dev/null 2>&1
"$tether" critical "$scratch/tight.yaml" --model lumped >"$scratch/critical.out"
nominal=$(awk '$1 == "critical_velocity:" { print $2; exit }' "$scratch/critical.out")
awk -v c="$nominal" -F, 'NR > 1 { r = $5 / c; if (r < 0.99 || r > 1.01) bad++ } END { exit bad > 0 || NR < 51 }' \
  "$scratch/tight/reliability.csv" && pass "modulus 1000: every lumped critical velocity within 1 % of tether critical's $nominal m/s" ||
  fail "modulus 1000: lumped critical velocities far from tether critical's $nominal"
# every case whose nominal margin is far from 1: that verdict in every row
verdicts=$(awk '/^load_cases:/ { c = 1 } c && /^  [^ ]/ { name = $1; sub(":", "", name) }
  c && $1 == "velocity_margin:" { v = $2 > 1.05 ? "arrested" : $2 < 0.95 ? "failed" : "near"
    printf "%s=%s ", name, v }' "$scratch/critical.out")
checked=0 wrong=0
column=11
for name in snap slow gust fast; do
  want=$(echo "$verdicts" | tr ' ' '\n' | awk -F= -v n="$name" '$1 == n { print $2 }')
  if [ "$want" = arrested ] || [ "$want" = failed ]; then
    checked=$((checked + 1))
    awk -F, -v k="$column" -v w="$want" 'NR > 1 && $k != w { bad++ } END { exit bad > 0 }' \
      "$scratch/tight/reliability.csv" || wrong=$((wrong + 1))
  fi
  column=$((column + 1))
done
[ "$checked" -ge 3 ] && [ "$wrong" -eq 0 ] &&
  pass "modulus 1000: $checked load cases far from their margin 1 ($verdicts) have tether critical's verdict in every realisation" ||
  fail "modulus 1000: $wrong of $checked load cases disagree with tether critical ($verdicts)"
# Ctrl-C inside a block (a lumped block of 1000 realisations takes
# seconds): the run stops at the next realisation, keeps no part of the
# block (status interrupted, 0 samples, exit 1), and --resume then writes
# the uninterrupted run's files
sed 's/samples: 200/samples: 1000/' "$problem" >"$scratch/long.yaml"
"$tether" reliability "$scratch/long.yaml" --model lumped --threads 2 --out "$scratch/long-full" >/dev/null 2>&1
"$tether" reliability "$scratch/long.yaml" --model lumped --threads 2 --out "$scratch/long" >/dev/null 2>"$scratch/long.err" &
pid=$!
sleep 1
kill -INT "$pid"
stopped=$(date +%s.%N)
wait "$pid"
code=$?
ended=$(date +%s.%N)
samples=$(awk '$1 == "samples:" { print $2; exit }' "$scratch/long/reliability.yaml" 2>/dev/null)
status=$(awk '$1 == "status:" { print $2; exit }' "$scratch/long/reliability.yaml" 2>/dev/null)
if [ "$code" -eq 1 ] && [ "$status" = interrupted ] && [ "$samples" = 0 ] &&
  awk -v a="$stopped" -v b="$ended" 'BEGIN { exit !(b - a < 3) }' && grep -q -- "--resume" "$scratch/long.err"; then
  pass "SIGINT inside a lumped block: exit 1 within $(awk -v a="$stopped" -v b="$ended" 'BEGIN { printf "%.2f", b - a }') s, status interrupted, no partial block"
else
  fail "SIGINT inside a lumped block: exit $code, status '$status', samples '$samples': $(head -c 300 "$scratch/long.err")"
fi
"$tether" reliability "$scratch/long.yaml" --model lumped --threads 2 --out "$scratch/long" --resume >"$scratch/long.out" 2>&1
if [ "$?" -eq 0 ] && cmp -s "$scratch/long-full/reliability.csv" "$scratch/long/reliability.csv" &&
  cmp -s "$scratch/long-full/reliability.yaml" "$scratch/long/reliability.yaml"; then
  pass "--resume after it: the uninterrupted run's files"
else
  fail "--resume after a stopped lumped block: $(head -c 300 "$scratch/long.out")"
fi
# errors
sed 's/seed: 7}/seed: 7, model: lumpy}/' "$problem" >"$scratch/bad.yaml"
expect 2 "bad.yaml:[0-9]+:[0-9]+: error: 'reliability.model' is 'lumpy'; allowed: exact \(.*\), lumped \(" \
  "$tether" reliability "$scratch/bad.yaml" --out "$scratch/bad"
expect 2 "unknown model 'lumpy'; allowed: exact, lumped" \
  "$tether" reliability "$problem" --model lumpy --out "$scratch/bad"
expect 2 "unknown model 'approx'; allowed: exact, lumped" \
  "$tether" reliability "$problem" --model approx --out "$scratch/bad"
sed 's/^tether:/reliability: {weibull_modulus: 20, seed: 1}\ntether:/' problems/large-slack.yaml >"$scratch/massless.yaml"
expect 2 "massless.yaml:[0-9]+:[0-9]+: error: reliability by the lumped-mass model: the lumped model needs the primaries' and secondaries' mass" \
  "$tether" reliability "$scratch/massless.yaml" --model lumped --out "$scratch/bad"
[ -e "$scratch/bad" ] && fail "a folder was made for a bad input" || pass "no folder made for a bad input"
report
