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
import sys
text = open(sys.argv[1]).read()
assert "  samples: 10000\n" in text
text = text.replace("  samples: 10000\n", "  samples: 200\n")
open(sys.argv[2], "w").write(text)
anchor = "  station_velocity: 0\n"
assert anchor in text
text = text.replace(anchor, anchor + "  kite: {area: 50, lift_coefficient: 1.0, drag_coefficient: 0.2}\n", 1)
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
def row(label, design, conventional, scale=1.0):
    got = rows.get(label)
    want = [six(scale * design), six(scale * conventional)]
    check(got == want, "%s: %s (capacity: %s)" % (label, got, want))
conv = cap["conventional_equal_load"]
tail = cap["tailoring"]
row("diameter [mm]", cap["diameter"], conv["diameter"], 1e3)
row("mass [kg]", cap["mass"], conv["mass"])
row("mass per length [kg/m]", cap["mass_per_length"], conv["mass_per_length"])
row("energy to failure [J]", cap["energy_to_failure"], conv["energy_to_failure"])
titles = {"exact": "exact model", "approx": "approximate model", "lumped": "lumped-mass model"}
for name, title in titles.items():
    row("critical velocity [m/s], " + title, cap["critical_velocity"][name],
        conv["critical_velocity"][name])
    row("arrested snap energy [J], " + title, cap["arrested_snap_energy"][name],
        conv["arrested_snap_energy"][name])
row("tether drag coefficient C_D,t", cap["drag_coefficient_tether"], conv["drag_coefficient_tether"])
row("power loss [% of the zero-drag power]", cap["power_loss"], conv["power_loss"], 100)
def tail_row(label, text):
    got = rows.get(label)
    check(got == [text], "%s: %s (capacity: %s)" % (label, got, text))
tail_row("buys: energy to failure", six(tail["energy_ratio"]) + " x")
for name, title in titles.items():
    tail_row("buys: critical velocity, " + title, "%+.6g m/s" % tail["critical_velocity_added"][name])
    tail_row("buys: arrested snap energy, " + title, "%+.6g J" % tail["arrested_snap_energy_added"][name])
tail_row("costs: mass", six(tail["mass_ratio"]) + " x")
tail_row("costs: diameter", six(tail["diameter_ratio"]) + " x")
tail_row("costs: power", "%+.6g points of the zero-drag power" % (100 * tail["power_loss_added"]))
# the conventional tether by the closed form: A = F S / strength,
# d = sqrt(4 A / (pi phi)), C_D,t = Cd_cyl d L / (4 S), loss = 1 - (C_D / (C_D + C_D,t))^2
area = 30000 * 1.5 / 3e9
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
        "a critical velocity of %.3g m/s (lumped-mass model) where the conventional tether fails "
        "the snap at any velocity" % cap["critical_velocity"]["lumped"]]
for w in want:
    check(w in sentence, "the sentence says: %s" % w)
check(conv["critical_velocity"]["lumped"] == 0 and conv["safety_factor"] < 2
      and "below 2" in sentence, "it says why: safety factor %s below 2" % conv["safety_factor"])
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
