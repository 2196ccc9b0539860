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

# a model's header included by the review
sed -i '0,/^#include "review.h"$/s//#include "review.h"\n#include "lumped.h"/' "$work/src/review.c"
if ! check_layers && grep -q '^FAIL lumped.h is included only by lumped.c (also by review.c)' "$work/out"; then
  pass "a planted #include \"lumped.h\" in review.c is caught"
else
  fail "the planted include passed: $(grep -c FAIL "$work/out") failures"
fi

# a model chosen by identity in the design layer
rm -rf "$work/src" && cp -r "$source_dir/src" "$work/src"
printf 'const void *tt_planted(void);\nconst void *tt_planted(void) { return &tt_model_exact; }\n' \
  >>"$work/src/design.c"
if ! check_layers && grep -q '^FAIL no &tt_model_<name> outside model.c: design.c:[0-9]' "$work/out"; then
  pass "a planted &tt_model_exact in design.c is caught"
else
  fail "the planted identity passed: $(grep FAIL "$work/out")"
fi
# a model looked up by a literal name in the optimizer
rm -rf "$work/src" && cp -r "$source_dir/src" "$work/src"
printf 'const void *tt_planted(void);\nconst void *tt_planted(void) { return tt_model_find("lumped"); }\n' \
  >>"$work/src/optimize.c"
if ! check_layers && grep -q '^FAIL no &tt_model_<name> outside model.c: optimize.c:[0-9]' "$work/out"; then
  pass "a planted tt_model_find(\"lumped\") in optimize.c is caught"
else
  fail "the planted lookup by name passed: $(grep FAIL "$work/out")"
fi
report
