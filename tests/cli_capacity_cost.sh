#!/usr/bin/env bash
# cli_capacity_cost.sh TETHER: what `tether capacity` prints of the system
# cost (src/MODEL.md section 15) against hand values computed here from the
# generated file's own numbers: diameter, mass_per_length,
# drag_coefficient_tether and power_loss (the Loyd formula itself), the
# conventional tether at equal working load (closed form: area, energy,
# elongation, mass, drag, power, and its exact critical velocity as a
# massless rod) and tailoring's ratios; without system.kite no power loss,
# with an element given directly no diameter, --model exact only exact
# entries.  Then bad tether.packing_factor and system.kite values: exit 2,
# file:line:column at the offending node, the key and the fix, nothing on
# stdout.  Run from the source folder.
set -u
. "$(dirname "$0")/lib.sh"
tether=$(absolute "$1")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# ---- the good files: python3 generates them, runs the command and compares
python3 - "$tether" "$scratch" >"$scratch/python.out" 2>&1 <<'PY'
import math, random, subprocess, sys
import yaml

tether, scratch = sys.argv[1], sys.argv[2]
rng = random.Random(27)

def say(ok, text):
    print(("ok   " if ok else "FAIL ") + text)

def close(label, observed, expected, rel=1e-12, scale=0.0):
    size = max(abs(expected), scale)
    ok = observed is not None and math.isfinite(observed) and abs(observed - expected) <= rel * size
    say(ok, "%s: observed %r expected %r" % (label, observed, expected))

def generate(connector, kite, direct, design, packing, cd_cyl):
    """One design's numbers (None where the file leaves a key out)."""
    g = dict(E=rng.uniform(5e10, 1.5e11), rho=rng.uniform(900, 2600),
             n=rng.randint(3, 60), Ap=rng.uniform(2e-6, 6e-5), lp=rng.uniform(0.5, 12),
             m=rng.uniform(5, 500), M=rng.uniform(500, 30000))
    g["sigma"] = g["E"] * rng.uniform(0.012, 0.04)  # fibres break at 1.2-4 %
    g["As"] = g["Ap"] * rng.uniform(1.2, 2.0)
    g["ls"] = g["lp"] * (1 + g["sigma"] / g["E"] * rng.uniform(1.2, 3.0))
    g["F1"] = rng.uniform(0.1, 0.3) * g["sigma"] * g["Ap"]
    g["F2"] = rng.uniform(0, 0.5) * g["F1"]
    g["Ac"], g["lc"] = ((g["Ap"] + g["As"]) * rng.uniform(1, 1.5), rng.uniform(0.02, 0.2)) if connector else (0, 0)
    g["kite"] = (rng.uniform(5, 300), rng.uniform(0.5, 1.6), rng.uniform(0.04, 0.3)) if kite else None
    g["cd_cyl"], g["phi"], g["direct"] = cd_cyl, packing, direct
    # a design's working load: above twice the steady force over the safety factor,
    # so that its conventional tether needs a snap to break (a critical velocity > 0)
    g["W"], g["SF"] = (rng.uniform(2.2, 4.0) * g["F1"], rng.uniform(1.1, 2.0)) if design else (None, None)
    return g

def write(g, path):
    r = repr
    s = ["name: generated",
         "materials: {fibre: {modulus: %s, strength: %s, density: %s}}" % (r(g["E"]), r(g["sigma"]), r(g["rho"])),
         "system:",
         "  airborne_mass: %s\n  station_mass: %s" % (r(g["m"]), r(g["M"])),
         "  airborne_force: %s\n  station_force: %s\n  snap_velocity: 20" % (r(g["F1"]), r(g["F2"]))]
    if g["kite"]:
        S, CL, CD = g["kite"]
        cd = "" if g["cd_cyl"] is None else ", tether_drag_coefficient: %r" % g["cd_cyl"]
        s.append("  kite: {area: %r, lift_coefficient: %r, drag_coefficient: %r%s}" % (S, CL, CD, cd))
    s += ["tether:", "  cells: %d" % g["n"]]
    for name, area, length in (("primary", g["Ap"], g["lp"]), ("secondary", g["As"], g["ls"])):
        if g["direct"] == name:  # the same element by its own numbers, without a material
            s.append("  %s: {axial_rigidity: %r, breaking_load: %r, linear_density: %r, length: %r}"
                     % (name, g["E"] * area, g["sigma"] * area, g["rho"] * area, length))
        else:
            s.append("  %s: {material: fibre, area: %r, length: %r}" % (name, area, length))
    if g["Ac"]:
        s.append("  connector: {material: fibre, area: %r, length: %r}" % (g["Ac"], g["lc"]))
    if g["phi"] is not None:
        s.append("  packing_factor: %r" % g["phi"])
    if g["W"] is not None:
        s += ["design:", "  objective: energy_to_failure", "  variables: {cells: {min: 3, max: 60}}",
              "  constraints: {mass_max: 1000, working_load: %r, safety_factor: %r}" % (g["W"], g["SF"])]
    with open(path, "w") as f:
        f.write("\n".join(s) + "\n")

def loyd(S, CL, cd):
    rho_air, wind = 1.225, 9.0
    return 2.0 / 27.0 * rho_air * wind ** 3 * S * CL * (CL / cd) ** 2

def hand_cost(g, area, mass, length):
    """diameter, mass_per_length, drag_coefficient_tether, power_loss (None: not printed)."""
    phi = 0.74 if g["phi"] is None else g["phi"]
    out = {"diameter": math.sqrt(4 * area / (math.pi * phi)), "mass_per_length": mass / length}
    if g["kite"]:
        S, CL, CD = g["kite"]
        cd_cyl = 1.2 if g["cd_cyl"] is None else g["cd_cyl"]
        cdt = 0.25 * cd_cyl * out["diameter"] * length / S
        out["drag_coefficient_tether"] = cdt
        out["power_loss"] = 1 - loyd(S, CL, CD + cdt) / loyd(S, CL, CD)
    return out

def capacity(path, *args):
    run = subprocess.run([tether, "capacity", path] + list(args), capture_output=True, text=True)
    say(run.returncode == 0 and run.stderr == "", "capacity %s %s: exit %d %s"
        % (path.split("/")[-1], " ".join(args), run.returncode, run.stderr.strip()))
    return yaml.safe_load(run.stdout) or {}

def check_keys(label, doc, present, absent):
    for key in present:
        say(key in doc, "%s: prints %s" % (label, key))
    for key in absent:
        say(key not in doc, "%s: no %s" % (label, key))

def check_file(label, g, models=("exact",)):
    path = "%s/%s.yaml" % (scratch, label)
    write(g, path)
    args = ["--model", models[0]] if len(models) == 1 else []
    out = capacity(path, *args)
    n, length = g["n"], g["n"] * g["lp"] + (g["n"] + 1) * g["lc"]
    mass = n * g["rho"] * (g["Ap"] * g["lp"] + g["As"] * g["ls"]) + (n + 1) * g["rho"] * g["Ac"] * g["lc"]
    close(label + ": length", out.get("length"), length)
    close(label + ": mass (connectors included)", out.get("mass"), mass)
    cost = hand_cost(g, g["Ap"] + g["As"], mass, length)
    if g["direct"]:
        del cost["diameter"]
        cost.pop("drag_coefficient_tether", None)
        cost.pop("power_loss", None)
    for key, value in cost.items():
        close("%s: %s" % (label, key), out.get(key), value)
    check_keys(label, out, cost.keys(),
               {"diameter", "drag_coefficient_tether", "power_loss"} - set(cost.keys()))
    for key in ("critical_velocity", "arrested_snap_energy"):
        say(sorted(out.get(key, {})) == sorted(models), "%s: %s by %s" % (label, key, ", ".join(models)))
    if g["direct"] == "primary":
        check_keys(label + " (no primary material)", out, [], ["conventional_equal_load", "tailoring"])
        return
    # the conventional tether at equal working load
    W, SF, source = (g["W"], g["SF"], "design.constraints.working_load") if g["W"] else \
        (g["F1"], 1.0, "system.airborne_force")
    c = out.get("conventional_equal_load", {})
    Fb = W * SF
    area = Fb / g["sigma"]
    k = g["E"] * area / length
    mu = g["m"] * g["M"] / (g["m"] + g["M"])
    feff = (g["M"] * g["F1"] + g["m"] * g["F2"]) / (g["m"] + g["M"])
    vc = 0.0 if feff >= Fb / 2 else math.sqrt((Fb * Fb / k - 2 * feff * Fb / k) / mu)
    hand = {"working_load": W, "safety_factor": SF, "area": area, "breaking_load": Fb,
            "energy_to_failure": 0.5 * Fb * Fb / k, "elongation_at_failure": Fb / k,
            "mass": g["rho"] * area * length, "length": length}
    hand.update(hand_cost(g, area, g["rho"] * area * length, length))
    for key, value in hand.items():
        close("%s conventional: %s" % (label, key), c.get(key), value)
    say(c.get("working_load_from") == source, "%s conventional: working_load_from %s (%s)"
        % (label, c.get("working_load_from"), source))
    check_keys(label + " conventional", c, [], {"drag_coefficient_tether", "power_loss"} - set(hand))
    scale = 1e-9 * math.sqrt(Fb * Fb / k / mu)
    close(label + " conventional: exact critical velocity (massless rod)",
          c.get("critical_velocity", {}).get("exact"), vc, 1e-9, scale)
    close(label + " conventional: exact arrested snap energy F_b^2 / (2k)",
          c.get("arrested_snap_energy", {}).get("exact"), 0.5 * Fb * Fb / k if vc > 0 else 0.0,
          1e-9, 1e-9 * Fb * Fb / k)
    for key in ("critical_velocity", "arrested_snap_energy"):
        say(sorted(c.get(key, {})) == sorted(models), "%s conventional: %s by %s"
            % (label, key, ", ".join(models)))
    t = out.get("tailoring", {})
    close(label + " tailoring: energy_ratio", t.get("energy_ratio"),
          out.get("energy_to_failure", math.nan) / hand["energy_to_failure"])
    close(label + " tailoring: mass_ratio", t.get("mass_ratio"), mass / hand["mass"])
    if g["direct"]:
        check_keys(label + " tailoring", t, [], ["diameter_ratio"])
    else:
        close(label + " tailoring: diameter_ratio", t.get("diameter_ratio"),
              cost["diameter"] / hand["diameter"])
    if g["kite"] and not g["direct"]:
        close(label + " tailoring: power_loss_added", t.get("power_loss_added"),
              cost["power_loss"] - hand["power_loss"], 1e-12, cost["power_loss"])  # of a difference
    else:
        check_keys(label + " tailoring", t, [], ["power_loss_added"])
    close(label + " tailoring: critical_velocity_added.exact",
          t.get("critical_velocity_added", {}).get("exact"),
          out.get("critical_velocity", {}).get("exact", math.nan) - vc, 1e-9, scale)
    for key in ("critical_velocity_added", "arrested_snap_energy_added"):
        say(sorted(t.get(key, {})) == sorted(models), "%s tailoring: %s by %s"
            % (label, key, ", ".join(models)))

check_file("connectors-design-load", generate(True, True, False, True, rng.uniform(0.5, 0.95), rng.uniform(0.9, 1.3)))
check_file("defaults-airborne-force", generate(False, True, False, False, None, None))
check_file("no-kite", generate(True, False, False, True, rng.uniform(0.5, 0.95), None))
check_file("direct-primary", generate(True, True, "primary", False, 0.8, 1.1))
# a secondary given directly: the design has no diameter, the conventional tether has
check_file("direct-secondary", generate(False, True, "secondary", True, 0.7, None))
# every model (a short tether: the lumped model's entries come at once)
g = generate(False, True, False, True, 0.74, None)
g["n"] = 4
check_file("every-model", g, ("exact", "approx", "lumped"))
PY
status=$?
while IFS= read -r line; do
  case "$line" in
    "ok   "*) pass "${line#ok   }" ;;
    *) fail "${line#FAIL }" ;;
  esac
done <"$scratch/python.out"
[ "$status" -eq 0 ] && pass "the hand values' script ran to its end" ||
  fail "the hand values' script stopped with exit $status"

# ---- bad input: exit 2, located, the key and the fix, nothing on stdout
# bad FILE LINE COLUMN PATTERN: `tether capacity FILE` fails with
# "FILE:LINE:COLUMN: error: " and PATTERN (grep -E) after it.
bad() {
  local file=$1 where="$2:$3" pattern=$4 out status
  out=$("$tether" capacity "$file" --model exact 2>"$scratch/stderr")
  status=$?
  local err
  err=$(cat "$scratch/stderr")
  if [ "$status" -ne 2 ]; then
    fail "$file -> exit $status, expected 2 (stderr: $err)"
  elif ! grep -Eq -- "^$file:$where: error: $pattern" <<<"$err"; then
    fail "$file -> '$err' is not '$file:$where: error: $pattern'"
  elif [ -n "$out" ]; then
    fail "$file -> printed on stdout although the input was bad: $out"
  else
    pass "$file -> exit 2 at $where: $err"
  fi
}

# problem KITE_LINE TETHER_LINE: a good file with one line in system: (line
# 8) and one after the tether's secondary (line 13), either may be "".
problem() {
  cat <<EOF
name: bad
materials: {f: {modulus: 1.1e11, strength: 3.0e9, density: 975}}
system:
  airborne_mass: 60
  station_mass: 20000
  airborne_force: 30000
  snap_velocity: 25
$1
tether:
  cells: 10
  primary:   {material: f, area: 1.5e-5, length: 4.9}
  secondary: {material: f, area: 2.0e-5, length: 5.3}
$2
EOF
}

k=0
for value in 0 1.5 -1 .nan; do
  k=$((k + 1))
  problem "" "  packing_factor: $value" >"$scratch/packing-$k.yaml"
  bad "$scratch/packing-$k.yaml" 13 19 "'tether.packing_factor' is ${value//./\\.}: must be > 0 and <= 1$"
done
# a quoted word is not a number (removing its quotes would not help); a
# quoted number is, without its quotes
problem "" '  packing_factor: "abc"' >"$scratch/packing-word.yaml"
bad "$scratch/packing-word.yaml" 13 19 \
  "'tether.packing_factor' must be a number \(> 0 and <= 1\), found the quoted string \"abc\"$"
problem "" '  packing_factor: "0.7"' >"$scratch/packing-quoted.yaml"
bad "$scratch/packing-quoted.yaml" 13 19 \
  "'tether.packing_factor' must be a number \(> 0 and <= 1\), found the quoted string \"0.7\"; remove the quotes$"

kite() { problem "  kite: $1" "" >"$scratch/kite-$2.yaml"; }
kite "{area: 0, lift_coefficient: 1.0, drag_coefficient: 0.2}" area
bad "$scratch/kite-area.yaml" 8 16 "'system.kite.area' is 0: must be a finite number > 0 m\^2$"
kite "{area: 50, lift_coefficient: 1.0}" missing
bad "$scratch/kite-missing.yaml" 8 9 "missing required key 'system.kite.drag_coefficient'"
kite "{area: 50, lift_coefficient: 1.0, drag_coefficient: 0.2, span: 3}" unknown
bad "$scratch/kite-unknown.yaml" 8 66 \
  "unknown key 'span' in system.kite; allowed: area, lift_coefficient, drag_coefficient, tether_drag_coefficient$"
kite "[50, 1.0, 0.2]" list
bad "$scratch/kite-list.yaml" 8 9 "'system.kite' must be a mapping, found a sequence"
kite "{area: 50, lift_coefficient: 1e9, drag_coefficient: 0.2}" lift
bad "$scratch/kite-lift.yaml" 8 38 "'system.kite.lift_coefficient' is 1e9: must be > 0 and <= 10$"

report
