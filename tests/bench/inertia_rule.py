#!/usr/bin/env python3
"""inertia_rule.py TETHER [DESIGNS]: how the inertia rule of src/MODEL.md
section 14 (what the truth-steered search constrains) compares with the
lumped-mass model on generated designs (default 200).  Figures only,
nothing asserted.

The rule is recomputed here from its formula (first stage's threshold
F1 = A_p s_u, compliance c_0 = n L_p / (E A_p), the reduced mass with the
tether's Rayleigh share, overshoot 2), independently of the C code; the
lumped model's lowest failing snap and first-break velocity of every case
come from `tether critical FILE --model lumped`.  Prints, for just-taut and
tensioned cases apart: the rule's relative error against the lumped
critical velocity (median, 90th percentile, worst), the fraction of verdicts
at a random snap velocity (0.3-1.5 x the rule's value) on which the two
disagree, split into the unsafe ones (the rule arrests, the lumped model
fails) and the conservative ones, and the fraction of cases in which the
lumped tether survives a broken primary (critical above first break: there
the rule, which takes the first break as failure, is conservative)."""
import math
import os
import random
import subprocess
import sys
import tempfile
import time

import yaml

TETHER = os.path.abspath(sys.argv[1])
COUNT = int(sys.argv[2]) if len(sys.argv) > 2 else 200
MATERIALS = {"uhmwpe": (1.1e11, 3.0e9, 975.0), "aramid": (7.0e10, 2.9e9, 1440.0)}


def rayleigh_mu(ma, ms, mt):
    a, c = ma + mt / 3.0, mt / 6.0
    if math.isinf(ms):
        return a
    b = ms + mt / 3.0
    return (a * b - c * c) / (a + b + 2.0 * c)


def rule(f1, c0, force, mu, tensioned):
    d1 = f1 * c0
    if tensioned:
        d0 = min(force, f1) * c0
        work = (d1 * d1 - d0 * d0) / (2 * c0) - force * (d1 - d0)
    else:
        work = d1 * d1 / (2 * c0) - force * d1
    return math.sqrt(2 * work / mu) if work > 0 else 0.0


def design(rng):
    kind = rng.choice(["kite", "rigid", "drone"])
    material = rng.choice(list(MATERIALS))
    e, su, rho = MATERIALS[material]
    if kind == "kite":
        ma, ms, force, length = rng.uniform(30, 90), rng.uniform(5e3, 3e4), rng.uniform(1e4, 4e4), rng.uniform(200, 500)
    elif kind == "rigid":
        ma, ms, force, length = rng.uniform(800, 2000), math.inf, rng.uniform(8e4, 2e5), rng.uniform(200, 450)
    else:
        ma, ms, force, length = rng.uniform(3, 12), rng.uniform(100, 500), rng.uniform(150, 600), rng.uniform(50, 150)
    n = rng.choice([5, 10, 20, 40, 80, 160])
    f1 = force * rng.uniform(2.05, 3.5)
    ap = f1 / su
    ratio, slack = rng.uniform(1.2, 2.0), rng.uniform(0.02, 0.3)
    lp = length / n
    return {
        "kind": kind, "material": material, "n": n, "ma": ma, "ms": ms, "force": force, "f1": f1,
        "c0": n * lp / (e * ap), "mt": n * rho * (ap * lp + ratio * ap * lp * (1 + slack)),
        "text": f"""name: rule
materials:
  m: {{modulus: {e:.6g}, strength: {su:.6g}, density: {rho:.6g}, retardation_time: 1.0e-6}}
system:
  airborne_mass: {ma:.6g}
  station_mass: {".inf" if math.isinf(ms) else "%.6g" % ms}
  airborne_force: {force:.6g}
  station_force: 0
  snap_velocity: 10
load_cases:
  - {{name: slack, snap_velocity: 10}}
  - {{name: tensioned, snap_velocity: 10, airborne_force: {1.2 * force:.6g}, initial_state: tensioned}}
tether:
  cells: {n}
  primary: {{material: m, area: {ap:.6g}, length: {lp:.6g}}}
  secondary: {{material: m, area: {ratio * ap:.6g}, length: {lp * (1 + slack):.6g}}}
"""}


def quantile(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(q * len(v)))] if v else float("nan")


def main():
    rng = random.Random(25)
    stats = {"slack": [], "tensioned": []}
    refused = []
    started = time.monotonic()
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "rule.yaml")
        for k in range(COUNT):
            d = design(rng)
            with open(path, "w") as f:
                f.write(d["text"])
            p = subprocess.run([TETHER, "critical", path, "--model", "lumped"], capture_output=True, text=True)
            if p.returncode != 0:
                refused.append(p.stderr.strip().splitlines()[-1] if p.stderr.strip() else "exit %d" % p.returncode)
                continue
            cases = yaml.safe_load(p.stdout)["load_cases"]
            mu_of = {"slack": rayleigh_mu(d["ma"], d["ms"], d["mt"]), "tensioned": rayleigh_mu(d["ma"], d["ms"], d["mt"])}
            force_of = {"slack": d["force"], "tensioned": 1.2 * d["force"]}
            for name in ("slack", "tensioned"):
                mu = mu_of[name]
                if not math.isinf(d["ms"]):
                    mu_plain = d["ma"] * d["ms"] / (d["ma"] + d["ms"])
                else:
                    mu_plain = d["ma"]
                # the effective force of the two-mass system: mu (Fa / ma)
                feff = mu_plain * force_of[name] / d["ma"]
                v_rule = rule(d["f1"], d["c0"], feff, mu, name == "tensioned")
                v_l = cases[name]["critical_velocity"]
                v_fb = cases[name]["first_break_velocity"]
                probe = v_rule * rng.uniform(0.3, 1.5)
                stats[name].append((v_rule, v_l, v_fb, probe, d["n"], d["kind"]))
    elapsed = time.monotonic() - started
    print(f"{COUNT} designs, {elapsed:.0f} s; the lumped model could not answer for {len(refused)}"
          + (f" (first: {refused[0][:160]})" if refused else ""))
    print("%-10s %6s %8s %8s %8s %10s %10s %10s %12s" % ("case", "count", "err_med", "err_p90", "err_max",
                                                           "disagree", "unsafe", "conserv.", "survives_break"))
    for name, rows in stats.items():
        errors = [abs(r[0] / r[1] - 1) for r in rows if r[1] > 0]
        unsafe = sum(1 for r in rows if r[3] < r[0] and not r[3] < r[1])
        conservative = sum(1 for r in rows if not r[3] < r[0] and r[3] < r[1])
        survives = sum(1 for r in rows if r[1] > r[2] * (1 + 1e-3))
        zero = sum(1 for r in rows if r[1] == 0)
        n = len(rows)
        print("%-10s %6d %8.3f %8.3f %8.3f %10.3f %10.3f %10.3f %12.3f" % (
            name, n, quantile(errors, 0.5), quantile(errors, 0.9), max(errors) if errors else float("nan"),
            (unsafe + conservative) / n, unsafe / n, conservative / n, survives / n))
        if zero:
            print(f"  {zero} of them fail at any velocity by the lumped model (rule: "
                  + ", ".join("%.1f" % r[0] for r in rows if r[1] == 0)[:200] + " m/s)")


if __name__ == "__main__":
    main()
