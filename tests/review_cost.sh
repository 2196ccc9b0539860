#!/usr/bin/env bash
# review_cost.sh TETHER: the review's "System cost" section (issue 27) on
# the bundled kite optimum (results/kite-100kw/optimum.yaml) with a
# system.kite section added:
#  - the section, its two tables, system-cost.svg and its figure in the
#    page, and the verdict sentence are there;
#  - every row of the tables equals what `tether capacity` prints for the
#    same file (to the review's 6 significant digits): diameter, mass, mass
#    per length, energy to failure, critical velocity and arrested snap
#    energy by every model (the lumped-mass model's the review reuses from
#    its truth check), drag coefficient, power loss, and tailoring's
#    ratios and differences; the conventional tether's diameter and power
#    loss also against the closed form of src/MODEL.md section 15;
#  - the sentence's numbers are capacity's (energy ratio, mass and
#    diameter ratios, the power points) and, the conventional tether's
#    critical velocity being 0, it says that it fails at any velocity;
#  - beside a Pareto table of power_loss the figure draws its points, with
#    critical_velocity its y axis is the critical velocity;
#  - the file without system.kite gets the sentence that the power cost
#    needs one instead of the figure.
# Run from the repository root.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

plain=$scratch/plain.yaml
kite=$scratch/kite.yaml
# (its reliability section's Monte Carlo on 200 realisations: light, and
# the system cost does not depend on it)
python3 - results/kite-100kw/optimum.yaml "$plain" "$kite" <<'PY'
import re
import sys
text = open(sys.argv[1]).read()
assert "  samples: 10000\n" in text
text = text.replace("  samples: 10000\n", "  samples: 200\n")
# the optimum carries the bundled kite's section: the plain file without it
kite = re.compile(r"  kite:\n(    [^\n]*\n)+")
assert kite.search(text)
open(sys.argv[2], "w").write(kite.sub("", text, 1))
text = kite.sub("  kite: {area: 50, lift_coefficient: 1.0, drag_coefficient: 0.2}\n", text, 1)
open(sys.argv[3], "w").write(text)
PY

"$tether" capacity "$kite" >"$scratch/capacity.yaml" || fail "capacity failed"
if "$tether" review "$kite" --out "$scratch/kite" >/dev/null 2>"$scratch/stderr"; then
  pass "review of the kite exits 0"
else
  fail "review of the kite failed: $(head -c 300 "$scratch/stderr")"
fi
[ -s "$scratch/kite/system-cost.svg" ] && pass "system-cost.svg written" || fail "system-cost.svg missing"
for id in cost cost-table tailoring-table figure-system-cost; do
  n=$(xmllint --xpath "count(//*[@id='$id'])" "$scratch/kite/review.html" 2>/dev/null)
  [ "$n" = 1 ] && pass "'$id' in the page" || fail "'$id' found $n times"
done

# every table row and the sentence against capacity's numbers
python3 - "$scratch/capacity.yaml" "$scratch/kite/review.md" <<'PY'
import math, re, sys, yaml
cap = yaml.safe_load(open(sys.argv[1]))
md = open(sys.argv[2], encoding="utf-8").read()
section = md[md.index("## System cost"):]
section = section[:section.index("\n## ", 3)]
rows = {}
for line in section.splitlines():
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if line.startswith("|") and len(cells) >= 2:
        rows[cells[0]] = cells[1:]
passed = failed = 0
def check(ok, text):
    global passed, failed
    print(("ok   " if ok else "FAIL ") + text)
    passed += bool(ok); failed += not ok
def six(v):
    return "%.6g" % v
conv = cap["conventional_equal_load"]
same = cap["conventional_equal_diameter"]
tail = cap["tailoring"]
def row(label, key, scale=1.0, sub=None):
    got = rows.get(label)
    pick = (lambda d: d[key][sub]) if sub else (lambda d: d[key])
    want = [six(scale * pick(cap)), six(scale * pick(conv)), six(scale * pick(same))]
    check(got == want, "%s: %s (capacity: %s)" % (label, got, want))
row("diameter [mm]", "diameter", 1e3)
row("mass [kg]", "mass")
row("mass per length [kg/m]", "mass_per_length")
row("energy to failure [J]", "energy_to_failure")
titles = {"exact": "exact model", "approx": "approximate model", "lumped": "lumped-mass model"}
for name, title in titles.items():
    row("critical velocity [m/s], " + title, "critical_velocity", sub=name)
    row("arrested snap energy [J], " + title, "arrested_snap_energy", sub=name)
row("tether drag coefficient C_D,t", "drag_coefficient_tether")
row("power loss [% of the zero-drag power]", "power_loss", 100)
def tail_row(label, text):
    got = rows.get(label)
    check(got == [text], "%s: %s (capacity: %s)" % (label, got, text))
tail_row("buys: energy to failure", six(tail["energy_ratio"]) + " x")
# a difference: "buys" when positive, else "costs", its magnitude
def signed_row(what, value, unit):
    tail_row(("buys: " if value >= 0 else "costs: ") + what, "%s %s" % (six(abs(value)), unit))
for name, title in titles.items():
    signed_row("critical velocity, " + title, tail["critical_velocity_added"][name], "m/s")
    signed_row("arrested snap energy, " + title, tail["arrested_snap_energy_added"][name], "J")
tail_row("costs: mass", six(tail["mass_ratio"]) + " x")
tail_row("costs: diameter", six(tail["diameter_ratio"]) + " x")
tail_row("costs: power", "%s points of the zero-drag power" % six(100 * tail["power_loss_added"]))
# the conventional tether by the closed form: A = F S k / strength (k the
# reliability margin: its 44 pieces, Weibull modulus 20, break below
# F S = 45 kN with probability 0.01: mean = F S (n / -ln(1 - p))^(1/m)
# Gamma(1 + 1/m)), d = sqrt(4 A / (pi phi)), C_D,t = Cd_cyl d L / (4 S),
# loss = 1 - (C_D / (C_D + C_D,t))^2
n, m, p = 44, 20.0, 0.01
margin = (n / -math.log1p(-p)) ** (1 / m) * math.gamma(1 + 1 / m)
check(abs(conv["reliability_margin"] / margin - 1) < 1e-9,
      "reliability margin %.9g against the closed form %.9g" % (conv["reliability_margin"], margin))
area = 30000 * 1.5 * margin / 3e9
d = math.sqrt(4 * area / (math.pi * 0.74))
cdt = 1.2 * d * 480 / (4 * 50)
loss = 1 - (0.2 / (0.2 + cdt)) ** 2
check(abs(conv["diameter"] / d - 1) < 1e-9 and rows["diameter [mm]"][1] == six(1e3 * d),
      "conventional diameter %s mm against the closed form %s" % (rows["diameter [mm]"][1], six(1e3 * d)))
check(rows["power loss [% of the zero-drag power]"][1] == six(100 * loss),
      "conventional power loss %s %% against the Loyd formula %s" % (
          rows["power loss [% of the zero-drag power]"][1], six(100 * loss)))
# the verdict sentence: its numbers are capacity's, in words they choose
sentence = next((l for l in section.splitlines() if l.startswith("Against the conventional")), "")
want = ["tailoring buys %.3gx the energy" % tail["energy_ratio"],
        "%.3gx the mass" % tail["mass_ratio"], "%.3gx the diameter" % tail["diameter_ratio"],
        "%.3g points of the zero-drag power (%.1f %% against %.1f %%)" % (
            100 * tail["power_loss_added"], 100 * cap["power_loss"], 100 * conv["power_loss"]),
        "%.3g m/s of critical velocity (lumped-mass model)" % -tail["critical_velocity_added"]["lumped"]]
for w in want:
    check(w in sentence, "the sentence says: %s" % w)
check(tail["critical_velocity_added"]["lumped"] < 0 and " for %.3g m/s" % -tail["critical_velocity_added"]["lumped"] in sentence,
      "the lost critical velocity is a cost (%s m/s)" % tail["critical_velocity_added"]["lumped"])
# the rod of the design's own diameter, here capped by the design's
# peak_force_max of 90 kN: its sentence
check(same["capped_at_peak_force"] is True and abs(same["breaking_load"] - 90000) < 1e-6,
      "the rod of the design's diameter is capped at peak_force_max: %s N" % same["breaking_load"])
same_sentence = next((l for l in section.splitlines()
                      if l.startswith("The strongest conventional rod the design's own limits allow")), "")
check("arrests snaps up to %.4g m/s by the lumped-mass model, against the design's %.4g m/s" % (
      same["critical_velocity"]["lumped"], cap["critical_velocity"]["lumped"]) in same_sentence and
      "peak_force_max of 90000 N" in same_sentence and
      "does not pay for itself in the snap" in same_sentence,
      "the capped rod's sentence: %s" % same_sentence[:200])
check(rows.get("quantity", [None, None, ""])[2] == "conventional, at the peak-force limit",
      "the table's fourth column names the peak-force limit (%s)" % rows.get("quantity"))
check("working load of %s N times the safety factor %s (design.constraints.working_load" % (
      six(conv["working_load"]), six(conv["safety_factor"])) in section,
      "it states the working load, safety factor and where they came from")
check("packing factor of 0.74" in section and "Cd_cyl 1.2" in section,
      "it states the packing factor and the tether drag coefficient")
print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
PY
[ $? -eq 0 ] && pass "the section's numbers are capacity's" || fail "the section's numbers differ from capacity's"

# beside a Pareto table of power_loss: its points in the figure, and with
# critical_velocity the y axis the critical velocity
legend() {
  python3 -c 'import html, re, sys; print("\n".join(html.unescape(t) for t in re.findall(r"<tspan[^>]*>([^<]*)</tspan>", open(sys.argv[1]).read())))' "$1"
}
for maximized in energy_to_failure critical_velocity; do
  mkdir -p "$scratch/front-$maximized"
  {
    echo "point,power_loss,$maximized,${maximized}_approx,gap,marginal"
    echo "1,0.15,12,12,0,"
    echo "2,0.2,25,25,0,2.6"
  } >"$scratch/front-$maximized/pareto.csv"
  "$tether" review "$kite" --out "$scratch/$maximized" --pareto "$scratch/front-$maximized/pareto.csv" \
    >/dev/null 2>"$scratch/stderr" || fail "review with a $maximized front failed: $(head -c 300 "$scratch/stderr")"
  text=$(legend "$scratch/$maximized/system-cost.svg")
  grep -q "Pareto front" <<<"$text" && pass "$maximized: the Pareto points are drawn" ||
    fail "$maximized: no Pareto points in the figure"
  grep -q "conventional tethers of larger area" <<<"$text" &&
    pass "$maximized: the line of conventional rods is drawn" ||
    fail "$maximized: no line of conventional rods in the figure"
done
text=$(legend "$scratch/critical_velocity/system-cost.svg")
grep -q "^critical velocity \[m/s\]$" <<<"$text" && grep -q "^Critical velocity (lumped-mass model)" <<<"$text" &&
  pass "a critical_velocity front: the y axis is the lumped-mass critical velocity" ||
  fail "a critical_velocity front: the y axis is not the critical velocity"
grep -q "energy to failure \[MJ\]" <<<"$(legend "$scratch/energy_to_failure/system-cost.svg")" &&
  pass "an energy_to_failure front: the y axis is the energy" || fail "an energy front: no energy axis"

# without system.kite: the sentence instead of the figure, the rest shown
"$tether" review "$plain" --out "$scratch/plain" >/dev/null 2>"$scratch/stderr" ||
  fail "review without a kite failed: $(head -c 300 "$scratch/stderr")"
[ ! -e "$scratch/plain/system-cost.svg" ] && pass "no kite: no system-cost.svg" || fail "no kite: a figure"
n=$(xmllint --xpath "count(//*[@id='figure-system-cost'])" "$scratch/plain/review.html" 2>/dev/null)
[ "$n" = 0 ] && pass "no kite: no figure in the page" || fail "no kite: the figure is in the page"
grep -q "The power cost needs a system.kite section" "$scratch/plain/review.md" &&
  pass "no kite: the sentence that the power cost needs a system.kite section" ||
  fail "no kite: no sentence about system.kite"
grep -q "^| mass \[kg\] | $(awk '/^mass:/ {printf "%.6g", $2}' "$scratch/capacity.yaml") |" "$scratch/plain/review.md" &&
  pass "no kite: the rest of the table is shown" || fail "no kite: no mass row"
if grep -q "power loss \[" "$scratch/plain/review.md"; then fail "no kite: a power loss row"; else pass "no kite: no power loss row"; fi
report
