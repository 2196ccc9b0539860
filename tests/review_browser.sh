#!/usr/bin/env bash
# review_browser.sh TETHER: the review's figures as a browser lays them out
# (issue 26, "figures a board reads"), measured by headless Chromium in
# every bundled review (results/*/review/review.html, which the
# results_regenerate test keeps equal to what the build writes) and in a
# review this build writes afresh:
#  - every figure of the page is at least 700 px wide in a 1000 px window
#    (the page's column is 860 px), its axes (the width its legend's frame
#    shares) at least 600 px;
#  - every figure has its legend (figure.h: <g class="legend"> with its
#    <g class="legend-frame">), and every legend lies entirely inside its
#    figure, its text inside its frame;
#  - the measurement can fail: a copy of a page with one legend label made
#    far longer than its frame is caught.
# Skipped (exit 77) only where Chromium is not installed.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "Chromium not installed: the browser checks are skipped"
  exit 77
fi

# measure PAGE: the page's figures as Chromium lays them out, one line per
# figure: "figure ID WIDTH FRAME LEGENDS PROBLEMS" (FRAME the narrowest
# legend frame's width, which is the axes' width; PROBLEMS "-" for none)
measure() {
  local copy=$scratch/measured.html
  python3 - "$1" "$copy" <<'PY'
import sys
page = open(sys.argv[1], encoding="utf-8").read()
script = r"""<script>
(function () {
  var lines = [], slack = 0.5;
  function inside(a, b) {  /* a inside b */
    return a.left >= b.left - slack && a.right <= b.right + slack &&
           a.top >= b.top - slack && a.bottom <= b.bottom + slack;
  }
  var figures = document.querySelectorAll("figure");
  for (var i = 0; i < figures.length; ++i) {
    var svg = figures[i].querySelector("svg");
    if (!svg) { lines.push("figure " + figures[i].id + " 0 0 no-svg"); continue; }
    var box = svg.getBoundingClientRect(), problems = [], narrowest = 0;
    var legends = svg.querySelectorAll("g.legend");
    for (var k = 0; k < legends.length; ++k) {
      var legend = legends[k], frame = legend.querySelector("g.legend-frame");
      if (!inside(legend.getBoundingClientRect(), box)) problems.push("legend" + k + "-outside-figure");
      if (!frame) { problems.push("legend" + k + "-no-frame"); continue; }
      var f = frame.getBoundingClientRect(), texts = legend.querySelectorAll("text");
      if (k == 0 || f.width < narrowest) narrowest = f.width;
      for (var t = 0; t < texts.length; ++t) {
        if (!inside(texts[t].getBoundingClientRect(), f)) problems.push("legend" + k + "-text" + t + "-outside-frame");
      }
    }
    lines.push("figure " + figures[i].id + " " + Math.round(box.width) + " " + Math.round(narrowest) +
               " " + legends.length + " " +
               (problems.length ? problems.join(",") : "-"));
  }
  var pre = document.createElement("pre");
  pre.id = "browser-measure";
  pre.textContent = "\n" + lines.join("\n") + "\n";
  document.body.appendChild(pre);
})();
</script>"""
open(sys.argv[2], "w", encoding="utf-8").write(page.replace("</body>", script + "</body>"))
PY
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$scratch/chrome" --window-size=1000,2000 --dump-dom "file://$copy" \
    2>/dev/null | sed -n '/<pre id="browser-measure">/,/<\/pre>/p' | grep '^figure '
}

# check_page PAGE: every figure at least 700 px wide, with legends, all inside
check_page() {
  local page=$1 lines
  lines=$(measure "$page")
  if [ -z "$lines" ]; then
    fail "$page: Chromium measured no figure"
    return
  fi
  while read -r _ id width frame legends problems; do
    if [ "$width" -ge 700 ] && [ "$frame" -ge 600 ]; then
      pass "$page $id: $width px wide, its axes and legend $frame px"
    else
      fail "$page $id: $width px wide (at least 700), its axes and legend $frame px (at least 600)"
    fi
    if [ "$legends" -ge 1 ] && [ "$problems" = "-" ]; then
      pass "$page $id: its $legends legend(s) inside the figure, their text inside the frame"
    else
      fail "$page $id: $legends legend(s): $problems"
    fi
  done <<<"$lines"
}

for page in results/*/review/review.html; do
  check_page "$page"
done

# a review written now by this build (a small problem with every kind of
# figure it has: the quasi-static, snap and lumped ones)
if "$tether" review problems/ha2021-n15.yaml --out "$scratch/fresh" >/dev/null 2>"$scratch/stderr"; then
  check_page "$scratch/fresh/review.html"
else
  fail "review of problems/ha2021-n15.yaml failed: $(head -c 300 "$scratch/stderr")"
fi

# the check can fail: one legend label ten times as long as its frame
python3 - "$scratch/fresh/review.html" "$scratch/planted.html" <<'PY'
import re, sys
page = open(sys.argv[1], encoding="utf-8").read()
start = page.index('<g class="legend">')
at = page.index("</tspan>", start)
long = "&#x57;" * 400
open(sys.argv[2], "w", encoding="utf-8").write(page[:at] + long + page[at:])
PY
planted=$(measure "$scratch/planted.html" | awk '$6 != "-"' | head -1)
case "$planted" in
  *outside*) pass "a planted label longer than its frame is caught: $planted" ;;
  *) fail "a planted label longer than its frame went unnoticed" ;;
esac
report
