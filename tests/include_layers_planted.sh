#!/usr/bin/env bash
# include_layers_planted.sh SOURCE_DIR: tests/include_layers.py catches a
# model header included outside its model and a model chosen by identity,
# each planted in a copy of src/ (and passes the copy without them).
set -uo pipefail
source_dir=$1
. "$source_dir/tests/lib.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
check_layers() { python3 "$source_dir/tests/include_layers.py" "$work/src" >"$work/out" 2>&1; }

cp -r "$source_dir/src" "$work/src"
check_layers && pass "the unchanged copy passes" || fail "the unchanged copy fails: $(grep FAIL "$work/out")"

# planted WHAT FILE PATTERN: a fresh copy of src/ with the text WHAT
# (printf format) appended to FILE fails, with a FAIL line matching PATTERN
planted() {
  rm -rf "$work/src" && cp -r "$source_dir/src" "$work/src"
  printf "$1" >>"$work/src/$2"
  if ! check_layers && grep -q "$3" "$work/out"; then
    pass "planted in $2: caught ($(grep -c '^FAIL' "$work/out") failures)"
  else
    fail "planted in $2: passed: $(grep FAIL "$work/out")"
  fi
}
# a model's header included by the review
planted '#include "lumped.h"\n' review.c '^FAIL lumped.h is included only by lumped.c (also by review.c)'
# a model chosen by identity in the design layer
planted 'const void *tt_planted(void);\nconst void *tt_planted(void) { return &tt_model_exact; }\n' \
  design.c '^FAIL no &tt_model_<name> outside model.c: design.c:[0-9]'
# a model looked up by a literal name in the optimizer
planted 'const void *tt_planted(void);\nconst void *tt_planted(void) { return tt_model_find("lumped"); }\n' \
  optimize.c '^FAIL no &tt_model_<name> outside model.c: optimize.c:[0-9]'
report
