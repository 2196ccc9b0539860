#!/usr/bin/env bash
# cli_mpi.sh TETHER TETHER_SINGLE [--light]: the build with MPI
# (-DTETHER_MPI=ON).  TETHER is the MPI program, TETHER_SINGLE the same
# commands linked without MPI (the reference).  Run from the repository
# root.  --light (the sanitizer build, where every run is ten times
# slower): fewer rank and thread combinations, a smaller killed run, no
# bundled sweep, optimize or killed sweeps; everything it runs is checked
# as in the full test.
#  - `tether pareto` and `tether reliability` on 1, 2 and 3 ranks (and on
#    1 or 2 threads per rank) write files byte-identical to the single
#    process's, and the bundled sweep's files are the committed ones (which
#    the build without MPI regenerates byte for byte: results_regenerate);
#  - `tether reliability` judged by the lumped model (reliability.model)
#    on 2 ranks writes the single process's files;
#  - `tether optimize` of a design for reliability (its re-check spread
#    over the ranks) writes the single process's files;
#  - a job killed by SIGKILL to mpirun mid-run leaves no rank behind, and
#    --resume on another rank count gives the same files, computing only
#    the units the killed run did not save (counted);
#  - only rank 0 prints; errors keep their exit code under mpirun.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
single=$(absolute "$2")
light=0
[ "${3:-}" = --light ] && light=1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# Open MPI: more ranks than cores; as root when CI runs as root; no
# single-copy shared memory (containers often forbid process_vm_readv)
mpi=(mpirun --oversubscribe --bind-to none --mca btl_vader_single_copy_mechanism none)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
ranks() { local n=$1; shift; "${mpi[@]}" -n "$n" "$@"; }

# Under the sanitizer build: Open MPI keeps allocations to the end by
# design; tests/lsan-openmpi.supp names its libraries, found in the leaks'
# stacks by the full unwinder, with its plugins kept loaded so that their
# frames have names.  (No effect on other builds.)
export OMPI_MCA_mca_base_component_disable_dlclose=1
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}fast_unwind_on_malloc=0"
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$(absolute "$(dirname "$0")/lsan-openmpi.supp"):print_suppressions=0"

# differing_files REFERENCE DIR: every file of REFERENCE (recursively)
# that DIR does not hold byte for byte, space-separated
differing_files() {
  local f list=""
  for f in $(cd "$1" && find . -type f | sort); do cmp -s "$1/$f" "$2/$f" || list="$list $f"; done
  echo "$list"
}

same_files() { # REFERENCE DIR FILES...: each file identical
  local ref=$1 dir=$2
  shift 2
  for f in "$@"; do cmp -s "$ref/$f" "$dir/$f" || { echo "$f"; return 1; }; done
  return 0
}

# ---- Pareto sweeps: 1, 2, 3 ranks against the single process ----------------------
small=tests/data/good/pareto-small.yaml
"$single" pareto "$small" --out "$scratch/p-single" --threads 1 >/dev/null
for n in 1 2 3; do
  for t in 1 2; do
    [ "$light" = 1 ] && [ "$n$t" != 21 ] && [ "$n$t" != 32 ] && continue
    ranks "$n" "$tether" pareto "$small" --out "$scratch/p-$n-$t" --threads "$t" >"$scratch/p.out" 2>"$scratch/p.err"
    code=$?
    processes=$(awk '$1 == "processes:" { print $2 }' "$scratch/p.out")
    if [ "$code" -eq 0 ] && [ "$processes" = "$n" ] && diff -r "$scratch/p-single" "$scratch/p-$n-$t" >/dev/null; then
      pass "pareto on $n rank(s) x $t thread(s): files identical to the single process's"
    else
      fail "pareto on $n x $t: exit $code, processes '$processes': $(diff -r "$scratch/p-single" "$scratch/p-$n-$t" | head -3) $(head -c 300 "$scratch/p.err")"
    fi
  done
done

# the bundled sweep on 2 ranks: the committed files
[ "$light" = 0 ] && ranks 2 "$tether" pareto problems/kite-100kw.yaml --out "$scratch/kite" --threads 1 >/dev/null 2>&1
if [ "$light" = 1 ]; then
  :
elif diff -r results/kite-100kw/pareto "$scratch/kite/pareto" >/dev/null &&
  differ=$(same_files results/kite-100kw "$scratch/kite" pareto.csv pareto.md pareto.yaml pareto-rejected.csv); then
  pass "the bundled sweep on 2 ranks writes the committed files ($(ls "$scratch/kite/pareto" | wc -l) point files)"
else
  fail "the bundled sweep on 2 ranks differs from results/kite-100kw: ${differ:-point files}"
fi

# ---- reliability: 1, 2, 3 ranks ----------------------------------------------------
rel=problems/kite-100kw-reliability.yaml
"$single" reliability "$rel" --samples 20000 --threads 1 --out "$scratch/r-single" >/dev/null
specs="1:1 2:1 3:1 2:2"
[ "$light" = 1 ] && specs="3:1 2:2"
for spec in $specs; do
  n=${spec%:*} t=${spec#*:}
  ranks "$n" "$tether" reliability "$rel" --samples 20000 --threads "$t" --out "$scratch/r-$n-$t" >"$scratch/r.out" 2>"$scratch/r.err"
  code=$?
  if [ "$code" -eq 0 ] && differ=$(same_files "$scratch/r-single" "$scratch/r-$n-$t" reliability.csv reliability.yaml) &&
    [ ! -e "$scratch/r-$n-$t/reliability-blocks" ]; then
    pass "reliability on $n rank(s) x $t thread(s): 20000 realisations identical to the single process's, blocks removed"
  else
    fail "reliability on $n x $t: exit $code, differs: ${differ:-} $(head -c 300 "$scratch/r.err")"
  fi
done

# reliability judged by the lumped model (its model travels to the ranks
# with the job; each rank loads the file's lumped: settings and load
# cases): a 1-cell tether (tests/data/good), 1100 realisations in 2
# blocks, on 2 ranks
lumped=$scratch/lumped.yaml
sed 's/samples: 200, seed: 7}/samples: 1100, seed: 3, model: lumped}/' tests/data/good/reliability-lumped.yaml >"$lumped"
"$single" reliability "$lumped" --threads 1 --out "$scratch/l-single" >/dev/null 2>&1
ranks 2 "$tether" reliability "$lumped" --threads 1 --out "$scratch/l-2" >"$scratch/l.out" 2>"$scratch/l.err"
code=$?
if [ "$code" -eq 0 ] && differ=$(same_files "$scratch/l-single" "$scratch/l-2" reliability.csv reliability.yaml) &&
  head -1 "$scratch/l-2/reliability.csv" | grep -q ",gust_lumped,fast_lumped$"; then
  pass "reliability --model lumped on 2 ranks: 1100 realisations identical to the single process's"
else
  fail "lumped reliability on 2 ranks: exit $code, differs: ${differ:-} $(head -c 300 "$scratch/l.err")"
fi

# ---- optimize: the re-check of a design for reliability over the ranks -------------
if [ "$light" = 0 ]; then
"$single" optimize "$rel" --out "$scratch/o-single" --threads 1 >/dev/null
ranks 3 "$tether" optimize "$rel" --out "$scratch/o-3" --threads 1 >/dev/null 2>"$scratch/o.err"
code=$?
if [ "$code" -eq 0 ] && differ=$(same_files "$scratch/o-single" "$scratch/o-3" optimum.yaml optimize.yaml optimize.md history.csv profile.csv); then
  pass "optimize of a design for reliability on 3 ranks: the single process's files"
else
  fail "optimize on 3 ranks: exit $code, differs: ${differ:-} $(head -c 300 "$scratch/o.err")"
fi
fi

# ---- SIGKILL to mpirun, then --resume on another rank count -----------------------
# kill_when VICTIM DIR PATTERN COUNT RANKS COMMAND...: runs the command on
# RANKS ranks under mpirun in the background and, once COUNT files
# matching PATTERN are in DIR, SIGKILLs mpirun (VICTIM mpirun) or the rank
# of that number (VICTIM 1: a run that loses a rank); then waits until no
# process of the job is left.
kill_when() {
  local victim=$1 dir=$2 pattern=$3 count=$4 n=$5
  shift 5
  "${mpi[@]}" -n "$n" "$@" >/dev/null 2>&1 &
  local pid=$! tries=0
  wait_for_files "$dir" "$pattern" "$count"
  if [ "$victim" = mpirun ]; then
    kill -9 "$pid" 2>/dev/null
  else
    for p in $(pgrep -f -- "$scratch/$(basename "$(dirname "$dir")")"); do
      if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$victim"; then
        kill -9 "$p"
      fi
    done
  fi
  wait "$pid" 2>/dev/null
  tries=0
  while pgrep -f -- "$scratch/$(basename "$(dirname "$dir")")" >/dev/null && [ "$tries" -lt 250 ]; do
    sleep 0.02
    tries=$((tries + 1))
  done
  ! pgrep -f -- "$scratch/$(basename "$(dirname "$dir")")" >/dev/null
}

big=150000 at=20
[ "$light" = 1 ] && big=30000 at=5
"$single" reliability "$rel" --samples "$big" --threads 1 --out "$scratch/big-single" >/dev/null
if kill_when mpirun "$scratch/big/reliability-blocks" '^block-.*\.txt$' "$at" \
  2 "$tether" reliability "$rel" --samples "$big" --threads 1 --out "$scratch/big"; then
  pass "SIGKILL to mpirun: no rank of the reliability run is left"
else
  fail "a rank outlived mpirun's SIGKILL"
fi
saved=$(ls "$scratch/big/reliability-blocks" | grep -c '^block-.*\.txt$')
blocks=$(((big + 1023) / 1024))
if [ -e "$scratch/big/reliability.csv" ] || [ "$saved" -ge "$blocks" ]; then
  fail "the killed run finished before the kill ($saved of $blocks blocks): the test proves nothing"
fi
ranks 3 "$tether" reliability "$rel" --samples "$big" --threads 1 --out "$scratch/big" --resume >"$scratch/big.out" 2>"$scratch/big.err"
code=$?
resumed=$(awk '$1 == "blocks_resumed:" { print $2 }' "$scratch/big.out")
computed=$(awk '$1 == "blocks_computed:" { print $2 }' "$scratch/big.out")
if [ "$code" -eq 0 ] && [ "$resumed" = "$saved" ] && [ "$computed" = $((blocks - saved)) ] &&
  differ=$(same_files "$scratch/big-single" "$scratch/big" reliability.csv reliability.yaml); then
  pass "killed at $saved of $blocks blocks, --resume on 3 ranks: $resumed read back + $computed computed = $blocks, files identical"
else
  fail "reliability resume: exit $code, resumed '$resumed' of $saved saved, computed '$computed', differs: ${differ:-} $(head -c 300 "$scratch/big.err")"
fi

if [ "$light" = 0 ]; then
# SIGINT to rank 0 alone (Ctrl-C there): it stops handing out blocks, takes
# the results of those already out, writes the statistics of the first
# blocks finished and ends every rank (exit 1); --resume finishes the run
"${mpi[@]}" -n 3 "$tether" reliability "$rel" --samples "$big" --threads 1 --out "$scratch/stop" \
  >/dev/null 2>"$scratch/stop.err" &
pid=$!
wait_for_files "$scratch/stop/reliability-blocks" '^block-.*\.txt$' 10
for p in $(pgrep -f -- "$scratch/stop"); do
  if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=0"; then kill -INT "$p"; fi
done
wait "$pid"
code=$?
status=$(awk '$1 == "status:" { print $2; exit }' "$scratch/stop/reliability.yaml" 2>/dev/null)
ranks 2 "$tether" reliability "$rel" --samples "$big" --threads 1 --out "$scratch/stop" --resume >/dev/null 2>&1
if [ "$code" -eq 1 ] && [ "$status" = interrupted ] &&
  differ=$(same_files "$scratch/big-single" "$scratch/stop" reliability.csv reliability.yaml); then
  pass "SIGINT to rank 0: every rank ends, exit 1, status interrupted; --resume on 2 ranks gives the same files"
else
  fail "SIGINT to rank 0: exit $code, status '$status', differs: ${differ:-} $(head -c 300 "$scratch/stop.err")"
fi

sed 's/optimizer: {max_evaluations: 4000, seed: 4}/optimizer: {max_evaluations: 400000, relative_tolerance: 1.0e-13, seed: 4}/; s/points: 6/points: 8/' \
  "$small" >"$scratch/heavy.yaml"
"$single" pareto "$scratch/heavy.yaml" --out "$scratch/heavy-single" --threads 2 >/dev/null
if kill_when mpirun "$scratch/heavy/pareto" 'run\.yaml$' 2 \
  2 "$tether" pareto "$scratch/heavy.yaml" --out "$scratch/heavy" --threads 1; then
  pass "SIGKILL to mpirun: no rank of the sweep is left"
else
  fail "a rank of the sweep outlived mpirun's SIGKILL"
fi
kept=$(ls "$scratch/heavy/pareto" | grep -c 'run\.yaml$')
[ "$kept" -lt 8 ] || fail "the killed sweep finished before the kill: the test proves nothing"
ranks 1 "$tether" pareto "$scratch/heavy.yaml" --out "$scratch/heavy" --threads 2 --resume >"$scratch/heavy.out" 2>"$scratch/heavy.err"
code=$?
resumed=$(awk '$1 == "resumed:" { print $2 }' "$scratch/heavy.out")
finished=$(awk '$1 == "finished:" { print $2 }' "$scratch/heavy.out")
differ=$(differing_files "$scratch/heavy-single" "$scratch/heavy")
if [ "$code" -eq 0 ] && [ "$resumed" = "$kept" ] && [ "$finished" = 8 ] && [ -z "$differ" ]; then
  pass "sweep killed with $kept of 8 points saved, --resume on 1 rank: $resumed read back + $((8 - resumed)) computed, files identical"
else
  fail "sweep resume: exit $code, resumed '$resumed' of $kept, finished '$finished', differs:$differ $(head -c 300 "$scratch/heavy.err")"
fi

# a run that loses a rank: MPI ends the job, the saved points survive
if kill_when 1 "$scratch/lost/pareto" 'run\.yaml$' 2 \
  3 "$tether" pareto "$scratch/heavy.yaml" --out "$scratch/lost" --threads 1; then
  pass "SIGKILL to rank 1: MPI ends the whole job, no rank is left"
else
  fail "after rank 1 was killed, a rank of the job is still running"
fi
kept=$(ls "$scratch/lost/pareto" | grep -c 'run\.yaml$')
[ "$kept" -lt 8 ] || fail "the sweep that lost a rank finished anyway: the test proves nothing"
ranks 2 "$tether" pareto "$scratch/heavy.yaml" --out "$scratch/lost" --threads 1 --resume >"$scratch/lost.out" 2>"$scratch/lost.err"
code=$?
resumed=$(awk '$1 == "resumed:" { print $2 }' "$scratch/lost.out")
differ=$(differing_files "$scratch/heavy-single" "$scratch/lost")
if [ "$code" -eq 0 ] && [ "$resumed" = "$kept" ] && [ -z "$differ" ]; then
  pass "sweep that lost a rank with $kept of 8 points saved, --resume on 2 ranks: $resumed read back, files identical"
else
  fail "lost-rank resume: exit $code, resumed '$resumed' of $kept, differs:$differ $(head -c 300 "$scratch/lost.err")"
fi
fi

# ---- only rank 0 speaks; errors keep their code ------------------------------------
"$single" check "$small" >"$scratch/check-single.out"
ranks 3 "$tether" check "$small" >"$scratch/check.out" 2>/dev/null
if cmp -s "$scratch/check-single.out" "$scratch/check.out"; then
  pass "tether check on 3 ranks prints once, what the single process prints"
else
  fail "tether check on 3 ranks printed $(wc -l <"$scratch/check.out") lines against $(wc -l <"$scratch/check-single.out")"
fi
printf 'name: x\nsystem: {airborne_mass: 1\n' >"$scratch/bad.yaml"
ranks 2 "$tether" pareto "$scratch/bad.yaml" --out "$scratch/bad" >/dev/null 2>"$scratch/bad.err"
code=$?
lines=$(grep -c "bad.yaml:[0-9]*:[0-9]*: error" "$scratch/bad.err")
if [ "$code" -eq 2 ] && [ "$lines" -eq 1 ] && [ ! -e "$scratch/bad" ]; then
  pass "a malformed file under mpirun: exit 2, one located error, no output"
else
  fail "malformed file under mpirun: exit $code, $lines error lines, $(head -c 300 "$scratch/bad.err")"
fi

report
