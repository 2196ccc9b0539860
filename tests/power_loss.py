#!/usr/bin/env python3
"""power_loss.py TETHER: the system-cost objective and constraints
(src/MODEL.md section 15) on problems this test generates, against their
closed forms:

 - `objective: power_loss` on 4 generated problems (UHMWPE and aramid,
   kites of 20 to 300 m^2, lengths 150 to 1000 m, working loads 5 to
   200 kN, strength ratios 1.1 to 1.6): the least power loss is the one
   of the least fibre area that carries the working load with its safety
   factor and the strength ratio at the shortest length,
   A_f = (1 + r) W SF / sigma at L = length_min, in closed form; the
   optimum's own diameter and power loss recomputed from its optimum.yaml;
   and two different starts give the same optimum, byte for byte;
 - `power_loss_max` and `diameter_max`: the energy-maximising optimum
   meets each limit and sits on it (the limit binds: more area would give
   more energy);
 - a Pareto sweep minimising power_loss: every point meets its own limit,
   and the energy to failure rises along the front;
 - located errors (exit 2, file:line:column): power_loss without
   system.kite, power_loss_max with a secondary given directly, a sweep of
   power_loss without system.kite.

Prints one line per check; exit status 1 when a check fails."""
import math
import os
import random
import re
import sys
import tempfile

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

TETHER = os.path.abspath(sys.argv[1])
CHECKS = Checks(TETHER)
check = CHECKS.check
run = CHECKS.run


MATERIALS = {  # modulus, strength, density
    "uhmwpe": (1.1e11, 3.0e9, 975.0),
    "aramid": (7.0e10, 2.9e9, 1440.0),
}


def problem(name, material, kite, length_min, load, sf, ratio, objective, extra=""):
    e, s, rho = MATERIALS[material]
    area = load * sf / s * 1.3
    cells = 40
    lp = length_min * 1.02 / cells
    return f"""name: {name}
materials:
  {material}: {{modulus: {e!r}, strength: {s!r}, density: {rho!r}}}
system:
  airborne_mass: 50
  station_mass: 15000
  airborne_force: {load!r}
  kite: {{area: {kite[0]!r}, lift_coefficient: {kite[1]!r}, drag_coefficient: {kite[2]!r}, tether_drag_coefficient: {kite[3]!r}}}
tether:
  cells: {cells}
  packing_factor: {kite[4]!r}
  primary:   {{material: {material}, area: {area!r}, length: {lp!r}}}
  secondary: {{material: {material}, area: {area * 1.5!r}, length: {lp * 1.1!r}}}
design:
  objective: {objective}
  variables:
    cells:          {{min: 10, max: 200}}
    primary.length: {{min: {lp / 4!r}, max: {lp * 4!r}}}
    primary.area:   {{min: {area / 4!r}, max: {area * 4!r}}}
    secondary.area: {{min: {area / 4!r}, max: {area * 6!r}}}
    slack_ratio:    {{min: 0.05, max: 0.3}}
  constraints:
    length_min: {length_min!r}
    length_max: {length_min * 1.2!r}
    working_load: {load!r}
    safety_factor: {sf!r}
    strength_ratio_min: {ratio!r}
{extra}  optimizer: {{max_evaluations: 4000}}
"""


def cost(doc, material):
    """diameter, power loss of an optimum.yaml's tether, by hand"""
    t = doc["tether"]
    k = doc["system"]["kite"]
    phi = t.get("packing_factor", 0.74)
    n = t["cells"]
    fibre = t["primary"]["area"] + t["secondary"]["area"]
    d = math.sqrt(4 * fibre / (math.pi * phi))
    length = n * t["primary"]["length"]
    if "connector" in t:
        length += (n + 1) * t["connector"]["length"]
    cdt = 0.25 * k.get("tether_drag_coefficient", 1.2) * d * length / k["area"]
    return d, 1 - (k["drag_coefficient"] / (k["drag_coefficient"] + cdt)) ** 2


def main():
    rng = random.Random(27)
    holder = tempfile.TemporaryDirectory(prefix="tether-power-")
    scratch = holder.name
    for i in range(4):
        material = ["uhmwpe", "aramid"][i % 2]
        kite = (rng.choice([20.0, 50.0, 150.0, 300.0]), rng.uniform(0.8, 1.2),
                rng.uniform(0.07, 0.2), rng.uniform(1.0, 1.2), rng.uniform(0.6, 0.9))
        length_min = rng.uniform(150, 1000)
        load = rng.uniform(5e3, 2e5)
        sf = rng.uniform(1.2, 2.0)
        ratio = rng.uniform(1.1, 1.6)
        path = os.path.join(scratch, f"p{i}.yaml")
        with open(path, "w") as f:
            f.write(problem(f"p{i}", material, kite, length_min, load, sf, ratio, "power_loss"))
        code, out, err = run("optimize", path, "--out", os.path.join(scratch, f"o{i}"))
        check(code == 0, f"p{i}: optimize power_loss exits 0 ({err.strip()[:200]})")
        if code != 0:
            continue
        summary = yaml.safe_load(out)
        with open(os.path.join(scratch, f"o{i}", "optimum.yaml")) as f:
            doc = yaml.safe_load(f)
        e, s, rho = MATERIALS[material]
        fibre = (1 + ratio) * load * sf / s
        d = math.sqrt(4 * fibre / (math.pi * kite[4]))
        cdt = 0.25 * kite[3] * d * length_min / kite[0]
        least = 1 - (kite[2] / (kite[2] + cdt)) ** 2
        got = summary["exact"]
        check(abs(got - least) <= 1e-6 * least,
              f"p{i}: least power loss {got:.9g} = closed form {least:.9g} "
              f"(A_f = (1 + r) W SF / sigma at length_min)")
        dh, ph = cost(doc, material)
        check(abs(ph - got) <= 1e-12 * got,
              f"p{i}: the optimum's power loss {got:.12g} recomputed from optimum.yaml {ph:.12g}")
        # a second start: the same optimum
        with open(path) as f:
            text = f.read()
        text2 = text.replace("cells:          {min: 10, max: 200}",
                             "cells:          {min: 10, max: 200, start: 150}")
        text2 = re.sub(r"slack_ratio:    \{min: 0.05, max: 0.3\}",
                       "slack_ratio:    {min: 0.05, max: 0.3, start: 0.25}", text2)
        path2 = os.path.join(scratch, f"p{i}b.yaml")
        with open(path2, "w") as f:
            f.write(text2.replace(f"name: p{i}", f"name: p{i}"))
        code2, out2, _ = run("optimize", path2, "--out", os.path.join(scratch, f"o{i}b"))
        with open(os.path.join(scratch, f"o{i}b", "optimum.yaml")) as f:
            doc2 = yaml.safe_load(f)
        check(code2 == 0 and doc2["tether"] == doc["tether"],
              f"p{i}: another start gives the same optimum tether")

    # power_loss_max and diameter_max bind an energy optimum
    for key, limit_of in (("power_loss_max", lambda c: c[1]), ("diameter_max", lambda c: c[0])):
        kite = (50.0, 1.0, 0.2, 1.2, 0.74)
        base = problem("lim", "uhmwpe", kite, 480.0, 30000.0, 1.5, 1.2, "energy_to_failure",
                       "    mass_max: 40\n")
        path = os.path.join(scratch, "lim.yaml")
        with open(path, "w") as f:
            f.write(base)
        run("optimize", path, "--out", os.path.join(scratch, "lim0"))
        with open(os.path.join(scratch, "lim0", "optimum.yaml")) as f:
            free = cost(yaml.safe_load(f), "uhmwpe")
        limit = limit_of(free) * 0.97
        with open(path, "w") as f:
            f.write(base.replace("    mass_max: 40\n", f"    mass_max: 40\n    {key}: {limit!r}\n"))
        code, out, err = run("optimize", path, "--out", os.path.join(scratch, "lim1"))
        with open(os.path.join(scratch, "lim1", "optimum.yaml")) as f:
            bound = limit_of(cost(yaml.safe_load(f), "uhmwpe"))
        check(code == 0 and bound <= limit * (1 + 1e-9) and bound >= limit * (1 - 1e-4),
              f"{key} {limit:.6g}: the optimum's {bound:.9g} meets it and sits on it")
        with open(os.path.join(scratch, "lim1", "optimize.yaml")) as f:
            report = yaml.safe_load(f)
        check(report["constraints"][key]["state"] == "active",
              f"{key}: optimize.yaml names it active")

    # power_loss_max alone bounds a maximised objective (the diameter times
    # the length): the file loads, and its optimum sits on the limit
    kite = (50.0, 1.0, 0.2, 1.2, 0.74)
    text = problem("bound", "uhmwpe", kite, 480.0, 30000.0, 1.5, 1.2, "energy_to_failure",
                   "    power_loss_max: 0.24\n")
    # no other bound: length_max goes (the template's only upper limit)
    text = re.sub(r"    length_max: [^\n]*\n", "", text)
    assert "length_max" not in text and "mass_max" not in text
    path = os.path.join(scratch, "bound.yaml")
    with open(path, "w") as f:
        f.write(text)
    code, out, err = run("optimize", path, "--out", os.path.join(scratch, "bound"))
    check(code == 0 and abs(yaml.safe_load(out)["exact"] > 0) and
          abs(cost(yaml.safe_load(open(os.path.join(scratch, "bound", "optimum.yaml"))), "uhmwpe")[1]
              - 0.24) <= 1e-4 * 0.24,
          f"power_loss_max alone bounds energy_to_failure: exit {code} ({err.strip()[:160]})")

    # a sweep of the power loss
    kite = (50.0, 1.0, 0.2, 1.2, 0.74)
    text = problem("sweep", "uhmwpe", kite, 480.0, 30000.0, 1.5, 1.2, "energy_to_failure",
                   "    mass_max: 40\n")
    text += "pareto: {minimize: power_loss, maximize: energy_to_failure, points: 4, range: [0.2, 0.26]}\n"
    path = os.path.join(scratch, "sweep.yaml")
    with open(path, "w") as f:
        f.write(text)
    code, out, err = run("pareto", path, "--out", os.path.join(scratch, "sw"))
    check(code == 0, f"pareto minimize power_loss exits 0 ({err.strip()[:200]})")
    if code == 0:
        with open(os.path.join(scratch, "sw", "pareto.csv")) as f:
            rows = [line.strip().split(",") for line in f]
        head = rows[0]
        check(head[1:3] == ["power_loss", "energy_to_failure"],
              f"pareto.csv columns point,power_loss,energy_to_failure ({head[:3]})")
        limits = [0.2 + 0.02 * k for k in range(4)]
        pts = [(int(r[0]), float(r[1]), float(r[2])) for r in rows[1:]]
        check(len(pts) >= 2 and all(p[1] <= limits[p[0] - 1] * (1 + 1e-9) for p in pts),
              f"every point meets its own power-loss limit ({[(p[0], p[1]) for p in pts]})")
        check(all(b[2] > a[2] for a, b in zip(pts, pts[1:])),
              "the energy to failure rises along the front")

    # located errors
    bad = problem("bad", "uhmwpe", (50.0, 1.0, 0.2, 1.2, 0.74), 480.0, 30000.0, 1.5, 1.2,
                  "power_loss")
    cases = [
        ("no kite", re.sub(r"  kite: \{[^\n]*\n", "", bad), r"bad\.yaml:\d+:\d+: error: .*system\.kite"),
        ("direct secondary",
         bad.replace("objective: power_loss", "objective: energy_to_failure").replace(
             "  constraints:\n", "  constraints:\n    power_loss_max: 0.3\n    mass_max: 40\n").replace(
             "secondary: {material: uhmwpe, area:", "secondary: {axial_rigidity: 3e6, breaking_load: 9e4, area_was:"),
         None),
        ("sweep without kite",
         re.sub(r"  kite: \{[^\n]*\n", "", bad.replace("objective: power_loss", "objective: energy_to_failure"))
         + "pareto: {minimize: power_loss, maximize: energy_to_failure, points: 3, range: [0.1, 0.2]}\n",
         r"bad\.yaml:\d+:\d+: error: 'pareto\.minimize: power_loss' needs .*system\.kite"),
    ]
    cases.append(("sweep range above 1",
                  bad.replace("objective: power_loss", "objective: energy_to_failure").replace(
                      "  constraints:\n", "  constraints:\n    mass_max: 40\n")
                  + "pareto: {minimize: power_loss, maximize: energy_to_failure, points: 3, range: [0.5, 2]}\n",
                  r"bad\.yaml:\d+:\d+: error: 'pareto\.range' is 2: must be > 0 and <= 1"))
    for what, text, pattern in cases:
        if what == "direct secondary":
            # the secondary given directly (its area unknown)
            text = re.sub(r"  secondary: \{[^\n]*\n",
                          "  secondary: {axial_rigidity: 3.0e6, breaking_load: 9.0e4, length: 13}\n",
                          text)
            text = re.sub(r"    secondary.area: [^\n]*\n", "", text)
            pattern = r"bad\.yaml:\d+:\d+: error: 'design\.constraints\.power_loss_max' needs .*material \+ area"
        path = os.path.join(scratch, "bad.yaml")
        with open(path, "w") as f:
            f.write(text)
        code, out, err = run("check", path)
        check(code == 2 and re.search(pattern, err) is not None and out == "",
              f"{what}: exit {code}, located error ({err.strip()[:240]})")
    return CHECKS.summary()


if __name__ == "__main__":
    sys.exit(main())
