#!/usr/bin/env bash
# cli_errors.sh TETHER: the command line's contract on bad input and usage.
# Every bad problem file: exit code 2, "file:line:column: error:" on
# stderr, nothing on stdout, no output file left behind.  Usage errors:
# exit 2.  Unwritable outputs: exit 1 and no partial file.  Run from tests/.
set -u
. "$(dirname "$0")/lib.sh"
tether=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT


# expect CODE PATTERN -- command...: exit code and a stderr pattern (grep -E)
expect() {
  local code=$1 pattern=$2
  shift 3
  local out err status
  out=$("$@" 2>"$scratch/stderr")
  status=$?
  err=$(cat "$scratch/stderr")
  if [ "$status" -ne "$code" ]; then
    fail "$* -> exit $status, expected $code (stderr: $err)"
  elif [ -n "$pattern" ] && ! grep -Eq -- "$pattern" <<<"$err"; then
    fail "$* -> stderr '$err' does not match '$pattern'"
  elif [ "$code" -eq 2 ] && [ -n "$out" ]; then
    fail "$* -> printed on stdout although the input was bad: $out"
  else
    pass "$* -> exit $status"
  fi
}

no_file() {
  if ls "$scratch"/out* >/dev/null 2>&1; then
    fail "$1: left an output file: $(ls "$scratch"/out*)"
    rm -f "$scratch"/out*
  else
    pass "$1: no output file"
  fi
}

for file in data/bad/*.yaml; do
  expect 2 "^${file}:[0-9]+:[0-9]+: error: " -- "$tether" check "$file"
  expect 2 "^${file}:[0-9]+:[0-9]+: error: " -- "$tether" capacity "$file" --curve "$scratch/out.csv"
  no_file "capacity $file"
  expect 2 "^${file}:[0-9]+:[0-9]+: error: " -- "$tether" simulate "$file" --velocity 10 \
    --history "$scratch/out-h.csv" --events "$scratch/out-e.csv"
  no_file "simulate $file"
  expect 2 "^${file}:[0-9]+:[0-9]+: error: " -- "$tether" critical "$file" --model both
  expect 2 "^${file}:[0-9]+:[0-9]+: error: " -- "$tether" compare "$file" --out "$scratch/out"
  no_file "compare $file"
done

good=data/good/material.yaml
expect 2 "cannot open the problem file" -- "$tether" check data/bad/no_such_file.yaml
expect 2 "unknown command 'frobnicate'" -- "$tether" frobnicate "$good"
expect 2 "" -- "$tether"
expect 2 "unknown option '--frob'" -- "$tether" capacity "$good" --frob
expect 2 "no problem file given" -- "$tether" capacity
expect 2 "more than one problem file" -- "$tether" check "$good" "$good"
expect 2 "option --curve needs a value" -- "$tether" capacity "$good" --curve
expect 2 "--velocity '-3': must be a finite number > 0" -- "$tether" simulate "$good" --velocity -3
expect 2 "--velocity '0': must be a finite number > 0" -- "$tether" simulate "$good" --velocity 0
expect 2 "--velocity 'nan'" -- "$tether" simulate "$good" --velocity nan
expect 2 "--velocity 'inf'" -- "$tether" simulate "$good" --velocity inf
expect 2 "--velocity '1e999'" -- "$tether" simulate "$good" --velocity 1e999
expect 2 "--samples '1'" -- "$tether" simulate "$good" --samples 1
expect 2 "unknown model 'quantum'; allowed: exact, approx, lumped, both" -- "$tether" simulate "$good" --model quantum
expect 2 "unknown model 'both'; allowed: exact, approx, lumped$" -- "$tether" bench "$good" --model both
expect 2 "write one model" -- "$tether" simulate "$good" --model both --history "$scratch/out.csv"
no_file "simulate --model both --history"
expect 2 "--velocities '1,,2'" -- "$tether" compare "$good" --velocities 1,,2
expect 2 "--velocities '1,-2'" -- "$tether" compare "$good" --velocities 1,-2
expect 2 "--velocities '3,'" -- "$tether" compare "$good" --velocities 3,
expect 2 "--cells '2.5'" -- "$tether" compare "$good" --cells 2.5
expect 2 "--cells '0'" -- "$tether" compare "$good" --cells 0
expect 1 "cannot write this file" -- "$tether" compare "$good" --out "$scratch/missing/out"
expect 2 "^data/good/direct.yaml:4:3: error: 'system.snap_velocity' is not given" -- \
  "$tether" simulate data/good/direct.yaml --history "$scratch/out.csv"
no_file "simulate without snap_velocity"
expect 2 "--repeat '0'" -- "$tether" bench "$good" --repeat 0
expect 2 "--cells 'x'" -- "$tether" bench "$good" --cells x
expect 2 "name the same file" -- "$tether" simulate "$good" --history "$scratch/out.csv" --events "$scratch/out.csv"

# Unwritable outputs fail the run (exit 1) and leave nothing behind.
expect 1 "cannot write this file: its folder .*/missing does not exist; create it first" -- "$tether" capacity "$good" --curve "$scratch/missing/out.csv"
expect 1 "cannot write this file" -- "$tether" simulate "$good" --history "$scratch/out.csv" \
  --events "$scratch/missing/out.csv"
no_file "simulate with one unwritable output"

# Help and version succeed.
for command in check capacity simulate critical compare bench; do
  expect 0 "" -- "$tether" "$command" --help
done
expect 0 "" -- "$tether" --help
expect 0 "" -- "$tether" --version

# A good run writes its file whole.
expect 0 "" -- "$tether" capacity "$good" --curve "$scratch/curve.csv"
if [ "$(head -n 1 "$scratch/curve.csv")" = "elongation_m,force_N,stage" ]; then
  pass "curve header"
else
  fail "curve header: $(head -n 1 "$scratch/curve.csv")"
fi
expect 0 "" -- "$tether" compare "$good" --cells 3,12 --velocities 5,9 --out "$scratch/cmp.csv"
if [ "$(wc -l <"$scratch/cmp.csv")" -eq 5 ] && grep -q '^| 12 | 9 |' "$scratch/cmp.md"; then
  pass "compare writes both tables, one row per combination"
else
  fail "compare tables: $(wc -l <"$scratch/cmp.csv") CSV lines"
fi
if ls "$scratch"/*.tmp.* >/dev/null 2>&1; then fail "temporary files left"; else pass "no temporary files left"; fi

# a folder path too long is an error, not a truncated folder
long=$(printf 'x%.0s' $(seq 1 5000))
expect 2 "--out: the path is longer than" -- "$tether" optimize ../problems/kite-100kw.yaml --out "$scratch/$long"
expect 2 "--out: the path is longer than" -- "$tether" pareto data/good/pareto-small.yaml --out "$scratch/$long"
expect 2 "--out: the path is longer than" -- "$tether" review ../problems/kite-100kw.yaml --out "$scratch/$long"

# regressions of a fresh-eyes review
expect 2 "--out: give a value" -- "$tether" optimize ../problems/kite-100kw.yaml --out=
sed 's/^tether:/tether:\n  scatter: {weibull_modulus: 10, seed: 9007199254740993}/' ../problems/kite-100kw.yaml |
  awk '!/^  scatter:/ || !seen++' >"$scratch/seed.yaml"
expect 2 "seed.yaml:[0-9]+:[0-9]+: error: 'tether.scatter.seed' is 9007199254740993: must be a whole number >= 0 and <= 9007199254740992" \
  -- "$tether" check "$scratch/seed.yaml"
"$tether" optimize data/good/optimize-grid2.yaml --out "$scratch/grid2" >/dev/null 2>&1
expect 1 "this profile spans [0-9]+ to [0-9]+ cells, not the reviewed design's 100" \
  -- "$tether" review ../problems/kite-100kw.yaml --profile "$scratch/grid2/profile.csv" --out "$scratch/badprofile"
[ -e "$scratch/badprofile" ] && fail "a review folder was made for a bad profile" || pass "no review folder made for a bad profile"

# issue 16, item 5: inputs that cannot stall the loader.  A 100,000-level
# flow nesting (200 kB) is refused where it passes 64 levels, in linear
# time (it took 42 s when libyaml built the document first); /dev/zero is
# refused at 16 MiB instead of consuming memory until it fails
python3 -c "n = 100000; open('$scratch/deep.yaml', 'w').write('name: deep\ndescription: ' + '[' * n + ']' * n + chr(10))"
started=$(date +%s%N)
expect 2 "deep.yaml:2:77: error: mappings and lists nest deeper than 64 levels here" -- "$tether" check "$scratch/deep.yaml"
elapsed=$((($(date +%s%N) - started) / 1000000))
[ "$elapsed" -lt 5000 ] && pass "the 100,000-level file is refused in $elapsed ms" || fail "the deep file took $elapsed ms"
expect 2 "/dev/zero:1:16777217: error: the file is larger than 16 MiB, the limit for a problem file" -- "$tether" check /dev/zero

# issue 16, item 1: an output that names a device is written in place,
# never renamed over (as root that replaced /dev/null with a regular file)
"$tether" capacity "$good" --curve /dev/null >/dev/null 2>"$scratch/stderr"
code=$?
[ "$code" -eq 0 ] && [ -c /dev/null ] && pass "--curve /dev/null: exit 0, /dev/null still a device" ||
  fail "--curve /dev/null: exit $code, $(ls -l /dev/null)"
if [ -e /dev/full ]; then
  expect 1 "/dev/full: error: error writing this file: No space left on device" -- "$tether" capacity "$good" --curve /dev/full
  [ -c /dev/full ] && pass "/dev/full still a device" || fail "/dev/full replaced"
fi
rows=$("$tether" simulate "$good" --history - 2>/dev/null | grep -c '^[0-9]')
[ "$rows" -gt 10 ] && pass "--history - writes the history to standard output ($rows rows)" ||
  fail "--history -: $rows rows on standard output"

# issue 16, item 2: an output that is the input file (by device and inode:
# the same name, another spelling, a symbolic link) is refused, exit 2,
# and the problem file is left as it was
cp "$good" "$scratch/m.yaml"
ln -s m.yaml "$scratch/link.yaml"
sum=$(sha256sum "$scratch/m.yaml" | cut -d' ' -f1)
expect 2 "--curve .*m.yaml is the input file" -- "$tether" capacity "$scratch/m.yaml" --curve "$scratch/m.yaml"
expect 2 "--curve .*m.yaml is the input file" -- "$tether" capacity "$scratch/link.yaml" --curve "$scratch/m.yaml"
expect 2 "--history .*is the input file" -- "$tether" simulate "$scratch/m.yaml" --history "$scratch/./m.yaml"
expect 2 "--events .*is the input file" -- "$tether" simulate "$scratch/m.yaml" --events "$scratch/link.yaml"
mkdir -p "$scratch/opt"
cp data/good/optimize-slack.yaml "$scratch/opt/optimum.yaml"
osum=$(sha256sum "$scratch/opt/optimum.yaml" | cut -d' ' -f1)
expect 2 "would write .*optimum.yaml over the input file" -- "$tether" optimize "$scratch/opt/optimum.yaml" --out "$scratch/opt"
[ "$(sha256sum "$scratch/m.yaml" | cut -d' ' -f1)" = "$sum" ] &&
  [ "$(sha256sum "$scratch/opt/optimum.yaml" | cut -d' ' -f1)" = "$osum" ] &&
  [ "$(ls "$scratch/opt")" = optimum.yaml ] &&
  pass "the refused inputs are unchanged and nothing was written beside them" ||
  fail "an input was changed or files were written: $(ls "$scratch/opt")"

# issue 16, items 3 and 4: figures go through the one atomic writer.  On a
# full disk (a file size limit: writes fail with EFBIG) the review fails,
# exit 1, and leaves the previous review's files as they were, with no
# temporary file; a symbolic link planted where PLplot's temporary file
# used to be (<figure>.tmp.<pid>) is never followed
"$tether" review "$good" --out "$scratch/rev" >/dev/null 2>&1
before=$(cd "$scratch/rev" && sha256sum * | sha256sum)
(ulimit -f 8; trap '' XFSZ; "$tether" review "$good" --out "$scratch/rev") >/dev/null 2>"$scratch/stderr"
code=$?
after=$(cd "$scratch/rev" && sha256sum * | sha256sum)
if [ "$code" -eq 1 ] && grep -q "error writing this file: File too large" "$scratch/stderr" &&
  [ "$before" = "$after" ] && ! ls "$scratch/rev" | grep -q tmp; then
  pass "review on a full disk: exit 1, the previous files untouched, no temporary file"
else
  fail "review on a full disk: exit $code, files changed: $([ "$before" = "$after" ] && echo no || echo yes), $(head -c 200 "$scratch/stderr") $(ls "$scratch/rev")"
fi
echo precious >"$scratch/target"
for pid in $(seq $$ $(($$ + 400))); do ln -sf "$scratch/target" "$scratch/rev/quasi-static.svg.tmp.$pid"; done
"$tether" review "$good" --out "$scratch/rev" >/dev/null 2>&1
[ "$(cat "$scratch/target")" = precious ] && pass "a planted symbolic link at a figure's old temporary name is not followed" ||
  fail "a planted symbolic link was followed: the target now holds $(head -c 60 "$scratch/target")"
rm -f "$scratch"/rev/*.tmp.*

# issue 16, item 8: SIGTERM or SIGHUP while a large history is being
# written (its temporary file seen): the command ends by that signal and
# leaves no file.  (SIGINT takes the same handler; a background job of a
# script ignores SIGINT, and the handler leaves an ignored signal ignored.)
for sig in TERM HUP; do
  mkdir -p "$scratch/sig-$sig"
  "$tether" simulate ../problems/ha2021-n1000.yaml --history "$scratch/sig-$sig/h.csv" \
    --samples 50000000 >/dev/null 2>&1 &
  pid=$!
  tries=0
  while ! ls "$scratch/sig-$sig" | grep -q '\.tmp\.' && [ "$tries" -lt 1000 ]; do
    sleep 0.01
    tries=$((tries + 1))
  done
  seen=$(ls "$scratch/sig-$sig" | grep -c '\.tmp\.')
  kill -s "$sig" "$pid"
  wait "$pid"
  code=$?
  left=$(ls "$scratch/sig-$sig" | wc -l)
  [ "$seen" -eq 1 ] && [ "$code" -gt 128 ] && [ "$left" -eq 0 ] &&
    pass "SIG$sig while simulate --history writes: ended by the signal ($code), its temporary file removed" ||
    fail "SIG$sig during simulate --history: temporary file seen $seen, exit $code, left $(ls "$scratch/sig-$sig")"
done

# issue 16, item 6: derived quantities that overflow or underflow though
# every input is in range are refused at the tether, by check and capacity
# alike, naming the keys involved
sed 's/length: 0.1}/length: 1.0e308}/' data/good/material.yaml >"$scratch/long-connector.yaml"
sed 's/uhmwpe: {modulus: 1.1e11, strength: 3.0e9/uhmwpe: {modulus: 1.1e11, strength: 3.0e-296/' \
  data/good/material.yaml >"$scratch/weak-material.yaml"
for cmd in check capacity; do
  expect 2 "long-connector.yaml:[0-9]+:[0-9]+: error: the tether's length, .* is not a representable number: reduce tether.cells, tether.primary.length or tether.connector.length" \
    -- "$tether" "$cmd" "$scratch/long-connector.yaml"
  expect 2 "weak-material.yaml:[0-9]+:[0-9]+: error: the conventional tether's energy .* check the material's strength, modulus and density" \
    -- "$tether" "$cmd" "$scratch/weak-material.yaml"
done

# a problem file whose name is not UTF-8 (Latin-1): the results name it
# with U+FFFD, and the run succeeds (libyaml refuses such text; the file
# used to fail as "out of memory")
latin=$(printf '%s/caf\351.yaml' "$scratch")
cp data/alloc/small.yaml "$latin"
if "$tether" reliability "$latin" --out "$scratch/latin" --threads 1 >/dev/null 2>"$scratch/stderr" &&
  grep -q "^input: .*caf$(printf '\357\277\275').yaml$" "$scratch/latin/reliability.yaml" &&
  iconv -f UTF-8 -t UTF-8 "$scratch/latin/reliability.yaml" >/dev/null 2>&1; then
  pass "a Latin-1 file name is written as U+FFFD into well-formed UTF-8 YAML, exit 0"
else
  fail "a Latin-1 file name: $(cat "$scratch/stderr")"
fi

report
