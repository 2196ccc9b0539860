#!/usr/bin/env bash
# cli_alloc_fail.sh ALLOCFAIL SELFTEST TETHER: allocation-failure injection
# in the style of SQLite's (tests/alloc_fail/).  ALLOCFAIL is tether linked
# with the injection: run with TETHER_ALLOC_FAIL=sweep it runs its command
# once for every n, the n-th of the allocations made by tether, libyaml and
# NLopt failing, and checks every run: no crash, no hang, no leak, exit 1
# saying "out of memory" (or exit 0 with the reference's output), and every
# file of the output folder either as it was before or whole as the
# reference run wrote it, nothing beside.
#  - the sweep finds each kind of planted defect in SELFTEST (a leak, a
#    crash, a silent failure, a half-written file, a stray file, exit 2, a
#    failure passed over) and none in its clean mode: the checks can fail;
#  - sweeps over loading (the bundled kite: every section of a problem
#    file), capacity --curve, simulate --history --events (exact and
#    lumped), reliability, optimize (a design for reliability) and review (with a
#    Pareto front, a profile, load cases and reliability), each output
#    folder holding an earlier run's files; loading and capacity also with
#    every allocation from the n-th on failing;
#  - each sweep fails every call site its reference run reached; the
#    number of distinct sites exercised is printed.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
allocfail=$(absolute "$1")
selftest=$(absolute "$2")
tether=$(absolute "$3")
root=$(pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
kite=$root/problems/kite-100kw.yaml
small=$root/tests/data/alloc/small.yaml
cd "$scratch" || exit 1
# the sweeps' progress lines (one at least every 20 s) go to the test's output
exec 3>&1

# sweep NAME MODE DIR VOLATILE COMMAND...: one sweep (MODE sweep or
# sweep+) of COMMAND writing into DIR (relative, or - for none); VOLATILE
# lists the standard-output keys that are timings.  Leaves NAME.log and
# NAME.sites; returns the sweep's status.
sweep() {
  local name=$1 mode=$2 dir=$3 volatile=$4
  shift 4
  local folder=()
  [ "$dir" != - ] && folder=(TETHER_ALLOC_FAIL_DIR="$dir")
  echo "     sweep $name ..."
  env TETHER_ALLOC_FAIL="$mode" "${folder[@]}" TETHER_ALLOC_FAIL_VOLATILE="$volatile" \
    TETHER_ALLOC_FAIL_SITES="$scratch/$name.sites" TETHER_ALLOC_FAIL_PROGRESS=/dev/fd/3 \
    "$@" >/dev/null 2>"$scratch/$name.log"
}

# check_sweep NAME MODE DIR VOLATILE COMMAND...: a sweep that must find no
# defect and fail every site it reached
check_sweep() {
  local name=$1
  if sweep "$@"; then
    local counted reached failed runs
    counted=$(awk '/counted allocations/ { print $(NF-6) }' "$name.log")
    reached=$(awk '/distinct sites reached/ { print $(NF-3) }' "$name.log")
    failed=$(awk '/sites failed:/ { print $5 }' "$name.log")
    runs=$(grep -o '[0-9]* exit 1, [0-9]* exit 2, [0-9]* exit 0' "$name.log")
    local how="the n-th allocation failing"
    [ "$2" = sweep+ ] && how="every allocation from the n-th on failing"
    if [ -n "$reached" ] && [ "$reached" = "$failed" ]; then
      pass "$name: $counted runs, $how ($runs), all $reached sites failed, no defect ($(awk '/defects,/ { print $(NF-4), $(NF-3) }' "$name.log"))"
    else
      fail "$name: $failed of $reached sites failed"
    fi
  else
    fail "$name: the sweep found defects (or could not run):"
    head -40 "$name.log"
  fi
}

# --- the checks can fail: planted defects --------------------------------------
mkdir -p self/out
cd self || exit 1
if sweep self-clean sweep out "" "$selftest" clean; then
  pass "selftest clean: no defect"
else
  fail "selftest clean: $(grep DEFECT "$scratch/self-clean.log" | head -3)"
fi
for planted in "leak:leaked" "crash:killed by signal" "silent:without saying 'out of memory'" \
  "partial:is neither the previous file nor the reference" "stray:stray.tmp is a stray file" \
  "usage:exit status 2 (bad input)" "ignored:succeeded with other standard output"; do
  mode=${planted%%:*}
  found=${planted#*:}
  if ! sweep "self-$mode" sweep out "" "$selftest" "$mode" &&
    grep -q "DEFECT.*$found" "$scratch/self-$mode.log"; then
    pass "selftest $mode: the sweep reports '$found'"
  else
    fail "selftest $mode: the planted defect was not found ($(tail -1 "$scratch/self-$mode.log"))"
  fi
done
cd "$scratch" || exit 1

# --- tether ------------------------------------------------------------------------
check_sweep loading sweep - "" "$allocfail" check "$kite"
check_sweep loading-persistent sweep+ - "" "$allocfail" check "$kite"

mkdir curve && echo previous >curve/curve.csv
check_sweep capacity sweep curve "" "$allocfail" capacity "$small" --curve curve/curve.csv
check_sweep capacity-persistent sweep+ curve "" "$allocfail" capacity "$small" --curve curve/curve.csv

mkdir sim && echo previous >sim/history.csv
check_sweep simulate sweep sim "" \
  "$allocfail" simulate "$small" --case gust --history sim/history.csv --events sim/events.csv
mkdir lumped && echo previous >lumped/history.csv
check_sweep simulate-lumped sweep lumped "" \
  "$allocfail" simulate "$small" --model lumped --case snap --history lumped/history.csv --samples 50

# reliability over an earlier run's files
"$tether" reliability "$kite" --out rel >/dev/null || fail "setup: the kite's reliability run failed"
# (a run that fails once its block is saved keeps it for --resume)
TETHER_ALLOC_FAIL_KEEP=reliability-blocks check_sweep reliability sweep rel run_time,units \
  "$allocfail" reliability "$small" --out rel --threads 1

# optimize into a folder that holds another problem's optimum
"$tether" optimize "$root/tests/data/good/optimize-grid2.yaml" --out opt --threads 1 >/dev/null
check_sweep optimize sweep opt run_time,profile_time,evaluations_per_second \
  "$allocfail" optimize "$small" --out opt --threads 1

# review an optimum with its profile and a Pareto front, over an earlier review
"$tether" optimize "$small" --out "$scratch/made/opt" --threads 1 >/dev/null
"$tether" pareto "$small" --out "$scratch/made/pareto" --threads 1 >/dev/null
"$tether" review "$scratch/made/opt/optimum.yaml" --out review --date previous \
  --pareto "$scratch/made/pareto/pareto.csv" >/dev/null
check_sweep review sweep review "" \
  "$allocfail" review "$scratch/made/opt/optimum.yaml" --out review --pareto "$scratch/made/pareto/pareto.csv"

# --- what was exercised ------------------------------------------------------------
sites=$(cat loading*.sites capacity*.sites simulate*.sites reliability.sites optimize.sites review.sites 2>/dev/null | sort -u)
in_tether=$(grep -c 'tether-allocfail+' <<<"$sites")
in_yaml=$(grep -c 'libyaml' <<<"$sites")
in_nlopt=$(grep -c 'libnlopt' <<<"$sites")
functions=$(grep 'tether-allocfail+' <<<"$sites" | sed 's/.*+//' |
  xargs -r addr2line -f -e "$allocfail" 2>/dev/null | awk 'NR % 2 == 1' | sed 's/\..*//' | sort -u | grep -c .)
if [ "$in_tether" -gt 0 ]; then
  pass "allocation sites exercised: $((in_tether + in_yaml + in_nlopt)) (tether $in_tether in $functions functions, libyaml $in_yaml, NLopt $in_nlopt)"
else
  fail "no allocation site of tether was exercised"
fi
report
