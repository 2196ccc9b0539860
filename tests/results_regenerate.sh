#!/usr/bin/env bash
# results_regenerate.sh TETHER: every committed result regenerates byte for
# byte.  Copies problems/ and results/ to a scratch folder, runs
# results/regenerate.sh there with the program under test, and compares
# every file of results/ (the histories the repository does not keep
# aside) with the repository's.  Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cp -r problems results "$scratch/"
# the regenerated files must come from this run, not from the copy
find "$scratch/results" -type f ! -name '*.sh' -delete
if (cd "$scratch" && bash results/regenerate.sh "$tether" >"$scratch/regenerate.log" 2>&1); then
  pass "results/regenerate.sh runs"
else
  fail "results/regenerate.sh failed: $(tail -5 "$scratch/regenerate.log")"
fi
count=0
different=0
while IFS= read -r file; do
  case "$file" in
    *history.csv | *.sh) continue ;;
  esac
  count=$((count + 1))
  if ! cmp -s "$file" "$scratch/$file"; then
    different=$((different + 1))
    fail "$file differs when regenerated: $(diff "$file" "$scratch/$file" 2>&1 | head -4 | tr '\n' ' ')"
  fi
done < <(find results -type f | sort)
[ "$different" -eq 0 ] && pass "all $count committed result files regenerate byte for byte"
# nothing new either (a result the repository lacks)
extra=$(cd "$scratch" && find results -type f ! -name '*history.csv' ! -name '*.sh' | sort |
  while IFS= read -r f; do [ -e "$OLDPWD/$f" ] || echo "$f"; done)
[ -z "$extra" ] && pass "regenerating writes no file the repository does not hold" ||
  fail "regenerated files the repository does not hold: $extra"
report
