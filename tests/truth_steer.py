#!/usr/bin/env python3
"""truth_steer.py TETHER [--quick]: the truth-steered optimization
(design.truth_model: lumped, src/MODEL.md section 14) on problems this test
generates, none of them bundled:

 - the bundled main job's committed optimum arrests every load case by the
   lumped model;
 - 8 problems (kites, rigid wings on a fixed anchor and drones; UHMWPE and
   aramid; 10 to 400 cells; a slack and a tensioned load case each, with
   arrest_all_load_cases): every job ends optimized with truth_recheck
   passed, and `tether critical --model lumped` on the written optimum.yaml
   (a separate process reading the file back) arrests every load case:
   critical velocity >= its snap velocity;
 - start independence: 4 different starts of one problem give the same
   optimum, byte for byte;
 - 3 small problems (2 design variables each): the optimum's objective is
   within 2 % of the best point of a brute-force grid (31 x 31, then two
   finer grids around its best), every grid point
   judged by the same constraints with the lumped model itself
   (`tether critical --model lumped` per point, `tether capacity` for the
   massless quantities).

Prints one line per check and the figures (rounds, corrections, times);
exit status 1 when a check fails."""
import math
import os
import random
import sys
import tempfile
import time

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

TETHER = os.path.abspath(sys.argv[1])
# TETHER_TEST_LIGHT=1 (the sanitizer build, where every run is ten times
# slower): 3 of the steered problems, 2 starts, 1 brute-force grid of 11 x 11
LIGHT = os.environ.get("TETHER_TEST_LIGHT") == "1"
CHECKS = Checks(TETHER)
check = CHECKS.check
run = CHECKS.run


MATERIALS = {
    # modulus [Pa], strength [Pa], density [kg/m^3]: Dyneema SK75-class
    # braid and Kevlar 29-class aramid (manufacturers' data, rounded)
    "uhmwpe": (1.1e11, 3.0e9, 975.0),
    "aramid": (7.0e10, 2.9e9, 1440.0),
}


def generate(rng, index, kind, material, cells_max, room=1.6, span=(0.3, 2.5, 0.3, 3.5)):
    """A problem text and its name: a system, two load cases and a design
    section whose limits a steered design can meet: the mass allows
    primaries `room` x as strong as the inertia rule asks for the slack
    snap (near 1: the arrest of a load case is what limits the design);
    `span` the bounds of the primary's and the secondary's area in units
    of the area the rule asks for."""
    modulus, strength, density = MATERIALS[material]
    if kind == "kite":
        ma, ms, force, length = rng.uniform(30, 90), rng.uniform(5e3, 3e4), rng.uniform(1e4, 4e4), rng.uniform(250, 500)
        v_slack, v_tens = rng.uniform(10, 25), rng.uniform(5, 15)
    elif kind == "rigid":
        ma, ms, force, length = rng.uniform(800, 2000), math.inf, rng.uniform(8e4, 2e5), rng.uniform(250, 450)
        v_slack, v_tens = rng.uniform(5, 15), rng.uniform(3, 8)
    else:  # drone
        ma, ms, force, length = rng.uniform(3, 12), rng.uniform(100, 500), rng.uniform(150, 600), rng.uniform(50, 150)
        v_slack, v_tens = rng.uniform(5, 15), rng.uniform(3, 8)
    mu = ma if math.isinf(ms) else ma * ms / (ma + ms)
    strain = strength / modulus
    # the rule's slack-case need (Rayleigh mass ignored), with room
    need = 2 * force + 1.3 * mu * v_slack ** 2 / (strain * length)
    need = max(need, 1.5 * force)
    area = need / strength
    mass_max = room * 2.5 * area * length * density
    station = ".inf" if math.isinf(ms) else "%.6g" % ms
    name = "gen-%d-%s-%s" % (index, kind, material)
    text = f"""name: {name}
materials:
  m: {{modulus: {modulus:.6g}, strength: {strength:.6g}, density: {density:.6g}, retardation_time: 1.0e-6}}
system:
  airborne_mass: {ma:.6g}
  station_mass: {station}
  airborne_force: {force:.6g}
  station_force: 0
  snap_velocity: {v_slack:.6g}
load_cases:
  - {{name: slack, snap_velocity: {v_slack:.6g}}}
  - {{name: tensioned, snap_velocity: {v_tens:.6g}, airborne_force: {1.25 * force:.6g}, initial_state: tensioned}}
tether:
  cells: 10
  primary: {{material: m, area: {area:.6g}, length: {length / 10:.6g}}}
  secondary: {{material: m, area: {1.3 * area:.6g}, length: {length / 10 * 1.1:.6g}}}
design:
  objective: energy_to_failure
  truth_model: lumped
  variables:
    cells: {{min: {min(10, cells_max)}, max: {cells_max}}}
    primary.length: {{min: {length / cells_max:.6g}, max: {length / 10:.6g}}}
    primary.area: {{min: {span[0] * area:.6g}, max: {span[1] * area:.6g}}}
    secondary.area: {{min: {span[2] * area:.6g}, max: {span[3] * area:.6g}}}
    slack_ratio: {{min: 0.01, max: 0.3}}
  constraints:
    mass_max: {mass_max:.6g}
    length_min: {length:.6g}
    length_max: {1.05 * length:.6g}
    working_load: {force:.6g}
    safety_factor: 1.5
    strength_ratio_min: 1.2
    arrest_all_load_cases: true
  optimizer:
    max_evaluations: 4000
    seed: {index + 1}
"""
    return name, text


def load(path):
    with open(path) as f:
        return yaml.safe_load(f)


def lumped_cases(optimum_path):
    code, out, err = run("critical", optimum_path, "--model", "lumped")
    if code != 0:
        return None, err
    return yaml.safe_load(out), ""


def steered_problems(work):
    rng = random.Random(20261222)
    # half of them tight: the mass leaves 5-15 % over the rule's need, so
    # that the arrest of a load case is active and the rounds correct it
    plans = [("kite", "uhmwpe", 60, 1.6), ("kite", "aramid", 400, 1.1), ("rigid", "uhmwpe", 40, 1.05),
             ("rigid", "aramid", 20, 1.6), ("drone", "uhmwpe", 100, 1.1), ("drone", "aramid", 30, 1.6),
             ("kite", "uhmwpe", 20, 1.05), ("drone", "uhmwpe", 10, 1.15)]
    for index, (kind, material, cells_max, room) in enumerate(plans):
        name, text = generate(rng, index, kind, material, cells_max, room)
        if LIGHT and index not in (3, 6, 7):
            continue
        path = os.path.join(work, name + ".yaml")
        with open(path, "w") as f:
            f.write(text)
        out_dir = os.path.join(work, name)
        started = time.monotonic()
        code, out, err = run("optimize", path, "--out", out_dir)
        elapsed = time.monotonic() - started
        if code != 0:
            check(False, f"{name}: optimize exit {code}: {err.strip()[:300]}")
            continue
        summary = load(os.path.join(out_dir, "optimize.yaml"))
        steer = summary.get("truth_recheck", {})
        rounds = steer.get("rounds", [])
        last = rounds[steer["adopted_round"] - 1] if isinstance(steer.get("adopted_round"), int) else {}
        corrections = ", ".join("%s %.3g/%.4g" % (c["name"], c["correction"], c["overshoot"])
                                for c in last.get("cases", []))
        check(summary["status"] == "optimized" and steer.get("passed") is True,
              f"{name}: optimized, truth_recheck passed ({summary['cells']} cells, "
              f"{steer.get('rounds_run')} round(s), velocity factor/overshoot {corrections}; {elapsed:.1f} s)")
        result, why = lumped_cases(os.path.join(out_dir, "optimum.yaml"))
        if result is None:
            check(False, f"{name}: critical --model lumped on optimum.yaml: {why.strip()[:300]}")
            continue
        margins = {k: v["critical_velocity"] / v["snap_velocity"] for k, v in result["load_cases"].items()}
        check(all(m >= 1.0 - 1e-9 for m in margins.values()),
              f"{name}: critical --model lumped on optimum.yaml arrests every case "
              + ", ".join("%s %.3f x" % (k, m) for k, m in margins.items()))


def start_independence(work):
    rng = random.Random(7)
    name, text = generate(rng, 20, "kite", "uhmwpe", 40)
    optima = []
    starts = [None, (12, 0.4), (35, 0.8), (20, 0.05)][: 2 if LIGHT else 4]
    for k, start in enumerate(starts):
        t = text
        if start is not None:
            t = t.replace("    cells: {min: 10, max: 40}", "    cells: {min: 10, max: 40, start: %d}" % start[0])
            t = t.replace("    slack_ratio: {min: 0.01, max: 0.3}",
                          "    slack_ratio: {min: 0.01, max: 0.3, start: %g}" % (0.01 + 0.29 * start[1]))
        path = os.path.join(work, "start-%d.yaml" % k)
        with open(path, "w") as f:
            f.write(t)
        run("optimize", path, "--out", os.path.join(work, "start-%d" % k))
        s = load(os.path.join(work, "start-%d" % k, "optimize.yaml"))
        optima.append((s["status"], s["variables"]))
    check(all(o == optima[0] for o in optima) and optima[0][0] == "optimized",
          "%d starts give the same steered optimum (%s)" % (len(starts), optima[0][1]))


def grid_values(bounds, points):
    return [lo + (hi - lo) * i / (points - 1) for (lo, hi) in [bounds] for i in range(points)]


def brute_force(work):
    """3 small problems: a few cells, 2 variables, a grid judged by the
    lumped model itself (3 variables made a grid that cannot resolve the
    thin band where the mass limit, the strength ratio and the arrest of
    the slack snap meet: 13^3 points on 3 levels reached 69 % of the
    optimum)."""
    rng = random.Random(99)
    specs = [("kite", "uhmwpe", ["primary.area", "secondary.area"]),
             ("drone", "aramid", ["primary.area", "slack_ratio"]),
             ("rigid", "aramid", ["primary.area", "slack_ratio"])]
    for index, (kind, material, free) in enumerate(specs):
        if LIGHT and index > 0:
            break
        # bounds around what the rule asks, so that the grid resolves the
        # thin band between the mass limit and the arrest of the slack snap
        name, text = generate(rng, 30 + index, kind, material, 10, 1.05, (0.8, 1.6, 0.9, 2.4))
        # fixed count and length: only the free variables move
        lines = []
        skip = False
        for line in text.splitlines():
            if line.startswith("  variables:"):
                skip = True
                lines.append(line)
                continue
            if skip and line.startswith("    "):
                key = line.split(":")[0].strip()
                if key in free:
                    lines.append(line)
                continue
            skip = False
            lines.append(line)
        text = "\n".join(lines) + "\n"
        doc = yaml.safe_load(text)
        path = os.path.join(work, name + ".yaml")
        with open(path, "w") as f:
            f.write(text)
        code, out, err = run("optimize", path, "--out", os.path.join(work, name))
        summary = load(os.path.join(work, name, "optimize.yaml"))
        best_opt = summary["objective"]["exact"] if summary["status"] == "optimized" else None
        limits = doc["design"]["constraints"]
        bounds = doc["design"]["variables"]
        n = 11 if LIGHT else 31 if len(free) == 2 else 13
        started = time.monotonic()
        evaluated = [0, 0]  # points on the grids, of them judged by the lumped model

        def grid_file(values):
            tether = yaml.safe_load(yaml.safe_dump(doc["tether"]))
            if "primary.area" in values:
                tether["primary"]["area"] = values["primary.area"]
            if "secondary.area" in values:
                tether["secondary"]["area"] = values["secondary.area"]
            if "slack_ratio" in values:
                tether["secondary"]["length"] = tether["primary"]["length"] * (1 + values["slack_ratio"])
            t = {key: v for key, v in doc.items() if key not in ("design", "tether")}
            t["tether"] = tether
            p = os.path.join(work, "grid-%d.yaml" % evaluated[0])
            with open(p, "w") as f:
                yaml.safe_dump(t, f)
            return p, tether

        def best_on(box):
            """The grid over `box` (a (lo, hi) per free variable): its most
            energetic point the massless constraints allow that the lumped
            model arrests in every case, as (energy, values) or None."""
            axes = [[lo + (hi - lo) * i / (n - 1) for i in range(n)] for (lo, hi) in box]
            candidates = []

            def visit(prefix):
                if len(prefix) < len(free):
                    for value in axes[len(prefix)]:
                        visit(prefix + [value])
                    return
                values = dict(zip(free, prefix))
                evaluated[0] += 1
                # the massless constraints in closed form (no scatter, no
                # connector): mass, first-break force, strength ratio
                t = doc["tether"]
                ap = values.get("primary.area", t["primary"]["area"])
                a_s = values.get("secondary.area", t["secondary"]["area"])
                lp = t["primary"]["length"]
                ls = lp * (1 + values["slack_ratio"]) if "slack_ratio" in values else t["secondary"]["length"]
                rho, su = MATERIALS[material][2], MATERIALS[material][1]
                mass = t["cells"] * rho * (ap * lp + a_s * ls)
                if not (mass <= limits["mass_max"] and ap * su >= 1.5 * limits["working_load"]
                        and a_s >= 1.2 * ap * (1 - 1e-12)):
                    return
                p, tether = grid_file(values)
                code, out, err = run("capacity", p, "--model", "exact")
                if code != 0:
                    return  # untailored: no design
                cap = yaml.safe_load(out)
                if abs(cap["mass"] - mass) > 1e-9 * mass:
                    raise AssertionError("capacity's mass %r against %r" % (cap["mass"], mass))
                candidates.append((cap["energy_to_failure"], p, values))

            visit([])
            for energy, p, values in sorted(candidates, key=lambda c: -c[0]):
                evaluated[1] += 1
                result, _ = lumped_cases(p)
                if result is not None and all(v["critical_velocity"] >= v["snap_velocity"]
                                              for v in result["load_cases"].values()):
                    return energy, values
            return None

        # a coarse grid over the bounds, then two finer ones around its best
        box = [(bounds[v]["min"], bounds[v]["max"]) for v in free]
        best_grid, found = None, None
        for level in range(3):
            found_here = best_on(box)
            if found_here is None:
                break
            if best_grid is None or found_here[0] > best_grid:
                best_grid, found = found_here
            step = [(hi - lo) / (n - 1) for (lo, hi) in box]
            box = [(max(bounds[v]["min"], found[v] - h), min(bounds[v]["max"], found[v] + h))
                   for v, h in zip(free, step)]
        elapsed = time.monotonic() - started
        if best_grid is None:
            check(False, f"{name}: no grid point passes")
            continue
        check(best_opt is not None and best_opt >= 0.98 * best_grid,
              f"{name} ({len(free)} variables): optimum {best_opt} J against the lumped grid's best "
              f"{best_grid:.6g} J ({evaluated[0]} grid points on 3 levels, {evaluated[1]} judged by "
              f"the lumped model, {elapsed:.1f} s)")


def bundled_main_job():
    """The README's main job as committed: its optimum arrests every load
    case by the lumped model (read back from results/)."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results", "kite-100kw",
                        "optimum.yaml")
    result, why = lumped_cases(path)
    if result is None:
        check(False, "results/kite-100kw/optimum.yaml: critical --model lumped: " + why.strip()[:300])
        return
    margins = {k: v["critical_velocity"] / v["snap_velocity"] for k, v in result["load_cases"].items()}
    check(all(m >= 1.0 for m in margins.values()),
          "the bundled main job's optimum arrests every load case by the lumped model: "
          + ", ".join("%s %.3f x" % (k, m) for k, m in margins.items()))


def main():
    with tempfile.TemporaryDirectory() as work:
        bundled_main_job()
        steered_problems(work)
        start_independence(work)
        brute_force(work)
    return CHECKS.summary()


if __name__ == "__main__":
    sys.exit(main())
