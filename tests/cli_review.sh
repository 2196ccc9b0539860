#!/usr/bin/env bash
# cli_review.sh TETHER: design review reports.
#  - review.html is well-formed (xmllint, as XML: stricter than HTML) and
#    has every section and figure (the reliability section and its two
#    figures with the bundled kite's reliability: section, and the lumped
#    response figure), each figure an inline SVG; the quasi-static legend's
#    energies in MJ (no exponent);
#  - every number in review.md matches what capacity, critical and simulate
#    print for the same file (to the report's 6 significant digits);
#  - the report is deterministic apart from the optional date line;
#  - headless Chromium renders the page to a non-blank screenshot with its
#    figures in colour (two hues of the Okabe-Ito palette or more; skipped, exit
#    77, where Chromium is not installed; CI installs it);
#  - bad input is exit 2, an unwritable folder exit 1;
#  - with three load cases (slack, tensioned, tensioned with other forces)
#    every case's row of the requirements table matches `critical` (its
#    critical velocity) and `simulate --case` (outcome, primaries broken,
#    peak force) for that case, and the verdict counts them;
#  - a figure whose values are equal but for rounding (a profile of one
#    cell count, its approximate and exact objective an ulp apart) is drawn:
#    PLplot's axis labelling did not end on a span of a few ulps.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
value() { awk -v k="$1:" '$1 == k { print $2; exit }'; }
six() { awk -v v="$1" 'BEGIN { printf "%.6g", v }'; }
# cell FILE LABEL COLUMN: a cell of the Markdown table row whose first cell is LABEL
cell() {
  awk -F'|' -v label="$2" -v col="$3" '{ gsub(/^ +| +$/, "", $2) } $2 == label {
    v = $(col + 2); gsub(/^ +| +$/, "", v); print v; exit }' "$1"
}

problem=problems/kite-100kw.yaml
out=$scratch/review
# a Pareto table to show beside the design (TETHER_TEST_LIGHT, the fast
# tier: the committed front; the sweep steers every point by the lumped
# model and takes a minute)
if [ -n "${TETHER_TEST_LIGHT:-}" ]; then
  mkdir -p "$scratch/front" && cp results/kite-100kw/pareto.csv "$scratch/front/pareto.csv"
else
  "$tether" pareto "$problem" --out "$scratch/front" >/dev/null
fi
if "$tether" review "$problem" --out "$out" --pareto "$scratch/front/pareto.csv" >/dev/null; then
  pass "review exits 0"
else
  fail "review failed"
fi
html=$out/review.html
md=$out/review.md
for f in review.html review.md quasi-static.svg snap-velocity.svg snap-critical.svg pareto-front.svg \
  reliability.svg fragility.svg lumped-response.svg system-cost.svg; do
  [ -s "$out/$f" ] && pass "$f written" || fail "$f missing"
done
if xmllint --noout "$html" 2>"$scratch/xmllint"; then pass "review.html is well-formed"; else fail "review.html: $(head -3 "$scratch/xmllint")"; fi
for id in verdict design system comparison figures figure-quasi-static figure-snap-velocity \
  figure-snap-critical requirements requirements-table assumptions pareto figure-pareto pareto-table reliability \
  reliability-table reliability-probabilities figure-reliability figure-fragility \
  figure-lumped-response cost cost-table tailoring-table figure-system-cost provenance; do
  n=$(xmllint --xpath "count(//*[@id='$id'])" "$html" 2>/dev/null)
  [ "$n" = 1 ] && pass "section or figure '$id' present" || fail "'$id' found $n times"
done
dups=$(grep -o ' id="[^"]*"' "$html" | sort | uniq -d | head -3)
[ -z "$dups" ] && pass "every id in the page is unique (inline figures do not share clip paths)" || fail "duplicate ids: $dups"
svgs=$(xmllint --xpath "count(//*[local-name()='figure']/*[local-name()='svg'])" "$html" 2>/dev/null)
[ "$svgs" = 8 ] && pass "eight figures embedded as inline SVG" || fail "$svgs inline SVG figures"
if grep -q 'W = ' "$out/quasi-static.svg" || grep -q '&#x57;&#x20;&#x3d;' "$out/quasi-static.svg"; then
  pass "the quasi-static figure's legend carries the energies"
else
  fail "no energies in the quasi-static legend"
fi
# PLplot writes text as character references: "W = <digits> MJ", no exponent
# (the bundled kite's energies are megajoules)
legend_text=$(python3 -c 'import html, re, sys; print("\n".join(html.unescape(t) for t in re.findall(r"<tspan[^>]*>([^<]*)</tspan>", open(sys.argv[1]).read())))' "$out/quasi-static.svg")
if grep -Eq 'W = [0-9]+(\.[0-9]+)? MJ$' <<<"$legend_text" && ! grep -q 'W = .*e[+-]' <<<"$legend_text"; then
  pass "the energies in the legend are in MJ: $(grep -m1 'W = ' <<<"$legend_text")"
else
  fail "legend energies: $(grep 'W = ' <<<"$legend_text" | head -3)"
fi

"$tether" capacity "$problem" --model exact >"$scratch/capacity"
"$tether" critical "$problem" >"$scratch/critical"
"$tether" critical "$problem" --model approx >"$scratch/critical-approx"
"$tether" simulate "$problem" >"$scratch/simulate"
"$tether" simulate "$problem" --model approx >"$scratch/simulate-approx"
check() { # check LABEL COLUMN EXPECTED SOURCE
  local got expected
  got=$(cell "$md" "$1" "$2")
  expected=$(six "$3")
  if [ "$got" = "$expected" ]; then pass "'$1' (column $2) = $got, as $4 prints"; else fail "'$1' (column $2): report $got, $4 $expected"; fi
}
check "critical velocity [m/s]" 1 "$(value critical_velocity <"$scratch/critical")" critical
check "critical velocity [m/s]" 2 "$(value critical_velocity <"$scratch/critical-approx")" "critical --model approx"
check "energy to failure [J]" 1 "$(value energy_to_failure <"$scratch/capacity")" capacity
check "energy gain" 1 "$(value energy_gain <"$scratch/capacity")" capacity
check "elongation at failure [m]" 1 "$(value elongation_at_failure <"$scratch/capacity")" capacity
check "first break force [N]" 1 "$(value first_break_force <"$scratch/capacity")" capacity
check "ultimate force [N]" 1 "$(value ultimate_force <"$scratch/capacity")" capacity
check "mass [kg]" 1 "$(value mass <"$scratch/capacity")" capacity
check "length [m]" 1 "$(value length <"$scratch/capacity")" capacity
check "peak force at the snap velocity [N]" 1 "$(value peak_force <"$scratch/simulate")" simulate
check "max elongation at the snap velocity [m]" 1 "$(value max_elongation <"$scratch/simulate")" simulate
check "end time at the snap velocity [s]" 1 "$(value end_time <"$scratch/simulate")" simulate
check "dissipated energy at the snap velocity [J]" 1 "$(value dissipated_energy <"$scratch/simulate")" simulate
check "peak force at the snap velocity [N]" 2 "$(value peak_force <"$scratch/simulate-approx")" "simulate --model approx"
check "max elongation at the snap velocity [m]" 2 "$(value max_elongation <"$scratch/simulate-approx")" "simulate --model approx"
check "end time at the snap velocity [s]" 2 "$(value end_time <"$scratch/simulate-approx")" "simulate --model approx"
broken=$(value broken_primaries <"$scratch/simulate")
if grep -q "the tether arrests the kite (exact model): $broken of 100 primaries break" "$md"; then
  pass "the verdict states the outcome and the $broken broken primaries simulate reports"
else
  fail "the verdict does not match simulate ($broken broken)"
fi

# a second run, with a date: byte-identical reports but for the revision line
"$tether" review "$problem" --out "$scratch/dated" --date 2026-12-13 --pareto "$scratch/front/pareto.csv" >/dev/null
if cmp -s <(grep -v 'Revision: ' "$html") <(grep -v 'Revision: ' "$scratch/dated/review.html") &&
  cmp -s <(grep -v '^Revision: ' "$md") <(grep -v '^Revision: ' "$scratch/dated/review.md") &&
  [ "$(grep -c 'Revision: ' "$html")" = 1 ]; then
  pass "a second run gives byte-identical reports (but for its date line)"
else
  fail "the report is not deterministic"
fi
grep -q "^Revision: problems/kite-100kw.yaml, SHA-256 [0-9a-f]\{16\}, reviewed with tether [0-9.]* on 2026-12-13\.$" "$scratch/dated/review.md" && pass "--date goes into the revision line" || fail "no date in the revision line"

# issue 16, item 11: the user's text, escaped for each format and never
# cut: control characters, a table's |, raw HTML, a 3000-byte description
# of two-byte characters (the old 2047-byte buffer cut one in half), and
# a --date with markup
python3 - "$scratch/hostile.yaml" <<'PY'
import sys
src = open("problems/ha2021-n15.yaml", encoding="utf-8").read()
desc = "tab\there, bell \\a, pipe | cell, <script>alert(1)</script> & " + "\u00e9" * 1490 + " END"
src = src.replace("description: seed paper case, 15 cells, glass-fibre/elastomer tailored tether",
                  'description: "' + desc + '"')
open(sys.argv[1], "w", encoding="utf-8").write(src)
PY
"$tether" review "$scratch/hostile.yaml" --out "$scratch/hostile" --date '<b>13 | Dec</b>' >/dev/null 2>"$scratch/stderr"
code=$?
hmd=$scratch/hostile/review.md
hhtml=$scratch/hostile/review.html
if [ "$code" -eq 0 ] && xmllint --noout "$hhtml" 2>/dev/null &&
  python3 -c 'import sys; [open(f, encoding="utf-8", errors="strict").read() for f in sys.argv[1:]]' "$hmd" "$hhtml" &&
  ! grep -q "<script>\|<b>" "$hmd" && grep -q "&lt;script&gt;" "$hmd" && grep -qF 'pipe \| cell' "$hmd" &&
  grep -qF '&lt;b&gt;13 \| Dec&lt;/b&gt;' "$hmd" && grep -q "é END" "$hmd" && grep -q "é END" "$hhtml" &&
  [ "$(grep -o "é" "$hmd" | wc -l)" -ge 1490 ] && ! grep -q "$(printf '\a')" "$hmd" "$hhtml"; then
  pass "hostile description and date: review.html well-formed, both files UTF-8, no raw HTML or bare | in review.md, the description whole"
else
  fail "hostile text: exit $code, $(xmllint --noout "$hhtml" 2>&1 | head -2) $(grep -c "<script>" "$hmd") raw script tags"
fi

expect 2 "^tests/data/bad/tailoring.yaml:8:55: error:" "$tether" review tests/data/bad/tailoring.yaml --out "$scratch/bad"
[ -e "$scratch/bad" ] && fail "a folder was made for a bad input" || pass "nothing written for a bad input"
expect 1 "cannot" "$tether" review problems/ha2021-n15.yaml --out /proc/forbidden/review
expect 2 "unknown option" "$tether" review "$problem" --colour

# the page in a real browser
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "$passed passed, $failed failed (Chromium not installed: the screenshot check is skipped)"
  [ "$failed" -eq 0 ] && exit 77
  exit 1
fi
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$scratch/chrome" --window-size=1000,12000 --screenshot="$scratch/review.png" \
  "file://$html" >/dev/null 2>&1
if [ -s "$scratch/review.png" ] && python3 tests/png_check.py "$scratch/review.png" --colour >"$scratch/png"; then
  pass "Chromium renders a non-blank page, its figures in colour: $(cat "$scratch/png")"
else
  fail "no usable screenshot: $(cat "$scratch/png" 2>/dev/null)"
fi
# three load cases: the requirements table against critical and simulate
cases=$scratch/cases.yaml
sed -e '/^load_cases:/,/^tether:/{/^tether:/!d}' -e 's/^job: optimize/load_cases:\n  - {name: snap-25, snap_velocity: 25}\n  - {name: gust, snap_velocity: 40, initial_state: tensioned}\n  - {name: brake, snap_velocity: 8, airborne_force: 45000, station_force: 10000, initial_state: tensioned}\njob: optimize/' \
  problems/kite-100kw.yaml >"$cases"
"$tether" review "$cases" --out "$scratch/cases" >/dev/null 2>&1
"$tether" critical "$cases" >"$scratch/cases-critical"
good=0
for spec in snap-25:slack gust:tensioned brake:tensioned; do
  name=${spec%%:*}
  state=${spec#*:}
  "$tether" simulate "$cases" --case "$name" >"$scratch/case-$name"
  label="load case $name ($state)"
  crit=$(awk -v n="  $name:" '$0 == n { c = 1 } c && $1 == "critical_velocity:" { print $2; exit }' "$scratch/cases-critical")
  # (the case's first row is the exact model's: model, quantity, value,
  # limit, margin, result, primaries broken, peak force)
  row_model=$(cell "$scratch/cases/review.md" "$label" 1)
  row_value=$(cell "$scratch/cases/review.md" "$label" 3)
  row_broken=$(cell "$scratch/cases/review.md" "$label" 7)
  row_peak=$(cell "$scratch/cases/review.md" "$label" 8)
  row_pass=$(cell "$scratch/cases/review.md" "$label" 6)
  outcome=$(value outcome <"$scratch/case-$name")
  broken=$(value broken_primaries <"$scratch/case-$name")
  # arrested: pass, or a warning when primaries broke (no max_broken_primaries set)
  want=pass
  [ "$outcome" = arrested ] && [ "$broken" != 0 ] && want=warning
  [ "$outcome" = failed ] && want=FAIL
  if [ -n "$crit" ] && [ "$row_model" = "exact model" ] && [ "$row_value" = "$(six "$crit")" ] &&
    [ "$row_broken" = "$broken of 100" ] &&
    [ "$row_peak" = "$(six "$(value peak_force <"$scratch/case-$name")")" ] &&
    [ "$row_pass" = "$want" ]; then
    good=$((good + 1))
  else
    fail "$label: review '$row_model' '$row_value' '$row_broken' '$row_peak' '$row_pass', critical '$crit', simulate $(tr '\n' ' ' <"$scratch/case-$name")"
  fi
done
[ "$good" = 3 ] && pass "three load cases: each requirements row matches critical and simulate --case"
grep -q "Of its 3 load cases the tether arrests" "$scratch/cases/review.md" &&
  pass "the verdict counts the load cases" || fail "no load-case sentence in the verdict"

# A design whose only cell count gives a profile of two values an ulp apart.
"$tether" optimize tests/data/alloc/small.yaml --out "$scratch/small" --threads 1 >/dev/null
if timeout 60 "$tether" review "$scratch/small/optimum.yaml" --out "$scratch/small-review" >/dev/null &&
  grep -q 'id="figure-profile"' "$scratch/small-review/review.html"; then
  pass "a profile whose values differ by an ulp is drawn (no endless axis labelling)"
else
  fail "the review of a one-count profile did not finish within 60 s"
fi

report
