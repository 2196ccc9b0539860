#!/usr/bin/env python3
"""awesio_check.py TETHER MODE: `tether awesio export|import` (src/awesio.h,
src/MODEL.md section 16).  Run from the source tree.

MODE roundtrip: on problems/kite-100kw.yaml (with and without a system.kite
  section) and on generated problems (other masses, materials, lengths,
  areas, cell counts, connectors, a fixed anchor): the export's conventional
  properties against a hand calculation from the problem file (1e-12); export
  -> import -> export gives the same conventional properties (1e-12), the
  same system and, through the extension, the same tailored design (`tether
  check` prints the same and the extension is the same); without the
  extension, import gives a one-cell conventional start whose re-export keeps
  the rope's length, diameter, density, modulus, breaking load, force and
  masses (1e-12), and a second pass is a fixed point.
MODE schema: the upstream example and every export validate against the
  vendored schema (tests/data/awesio/system_schema.yml) with jsonschema's
  Draft-07 validator, and a broken example does not (the validator can fail).
  Exits 77 (skipped) only when python3's jsonschema module is missing.
MODE errors: malformed awesIO files each get file:line:column, exit code 2
  and no output file.

Prints one line per check and "N passed, N failed"; exit 1 on a failure.
"""
import copy
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

try:
    import yaml
except ImportError:
    print("SKIP: python3's yaml module is missing (Debian: python3-yaml)")
    sys.exit(77)

TETHER, MODE = sys.argv[1], sys.argv[2]
DATA = os.path.join("tests", "data", "awesio")
SCHEMA = os.path.join(DATA, "system_schema.yml")
EXAMPLE = os.path.join(DATA, "soft_kite_pumping_ground_gen_system.yml")
EXT = "tether_tailored_design"
PACKING = 0.74
CHECKS = Checks(TETHER)
check = CHECKS.check


class Loader(yaml.SafeLoader):
    """YAML 1.2 floats (1e-06 without a dot), as the awesIO validator's
    ruamel.yaml reads them; PyYAML's 1.1 rules would read them as strings."""


Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(\d+\.?\d*([eE][-+]?\d+)?|\.\d+([eE][-+]?\d+)?|\.inf|\.nan)$"),
    list("-+0123456789."))


def load(path):
    with open(path, encoding="utf-8") as f:
        return yaml.load(f, Loader=Loader)


def dump(data, path):
    with open(path, "w", encoding="utf-8") as f:
        yaml.safe_dump(data, f, sort_keys=False)


def run(*args):
    return subprocess.run([TETHER, *args], capture_output=True, text=True)


def close(a, b, tol=1e-12):
    return a == b or abs(a - b) <= tol * max(abs(a), abs(b))


BASE = load(os.path.join("problems", "kite-100kw.yaml"))
for key in ("design", "pareto", "reliability", "job"):
    BASE.pop(key, None)


def problems():
    """(label, problem dict): the bundled kite and generated variants."""
    yield "kite-100kw", load(os.path.join("problems", "kite-100kw.yaml"))
    kite = copy.deepcopy(BASE)
    kite["system"]["kite"] = {"area": 50, "lift_coefficient": 1.0, "drag_coefficient": 0.2}
    yield "kite-100kw+kite", kite
    variants = [  # cells, lp, ls, Ap, As, connector (area, length) or None, material, masses
        (7, 12.5, 13.9, 2.1e-5, 3.3e-5, (6e-5, 0.05), (9.5e10, 2.7e9, 970), (35.0, 1.0e4)),
        (1, 300.0, 330.0, 8e-6, 1.1e-5, None, (1.2e11, 3.3e9, 980), (12.5, float("inf"))),
        (250, 1.9, 2.05, 3.7e-5, 5.2e-5, (1e-4, 0.02), (7.0e10, 2.2e9, 1440), (180.0, 5e4)),
        (40, 9.0, 9.9, 1.2e-5, 1.5e-5, (3e-5, 0.2), (1.1e11, 3.0e9, 975), (60.0, 2e4)),
        (3000, 0.2, 0.215, 5e-6, 9e-6, None, (1.3e11, 3.6e9, 975), (8.0, 900.0)),
    ]
    for i, (n, lp, ls, ap, as_, conn, (e, s, rho), (m, big_m)) in enumerate(variants):
        p = {"name": "generated-%d" % i,
             "materials": {"fibre%d" % i: {"modulus": e, "strength": s, "density": rho}},
             "system": {"airborne_mass": m, "station_mass": big_m, "airborne_force": 1.1e4 * (i + 1),
                        "station_force": 50.0 * i, "snap_velocity": 10.0 + i},
             "tether": {"cells": n,
                        "primary": {"material": "fibre%d" % i, "area": ap, "length": lp},
                        "secondary": {"material": "fibre%d" % i, "area": as_, "length": ls}}}
        if conn is not None:
            p["tether"]["connector"] = {"material": "fibre%d" % i, "area": conn[0], "length": conn[1]}
        if i == 3:  # what only the extension carries: scatter, damping, a model section, a case
            p["tether"]["scatter"] = {"weibull_modulus": 25, "seed": 11}
            p["materials"]["fibre3"]["retardation_time"] = 2e-6
            p["lumped"] = {"segments_per_element": 2, "initial_velocity": "rest"}
            p["load_cases"] = [{"name": "gust", "snap_velocity": 12, "airborne_force": 3e4,
                                "initial_state": "tensioned"}]
        if i % 2 == 0:
            p["system"]["kite"] = {"area": 20.0 + 10 * i, "lift_coefficient": 0.9,
                                   "drag_coefficient": 0.1 + 0.02 * i,
                                   "tether_drag_coefficient": 1.0 + 0.05 * i}
            p["tether"]["packing_factor"] = 0.6 + 0.05 * i
        yield p["name"], p


def hand(p):
    """The conventional equivalents of problem dict p (src/MODEL.md
    section 16) by hand: identical cells, the stage law in compliances."""
    t, mats = p["tether"], p["materials"]
    n = t["cells"]
    pr, se, co = t["primary"], t["secondary"], t.get("connector")
    mat = lambda el: mats[el["material"]]
    ea = lambda el: mat(el)["modulus"] * el["area"]
    brk = lambda el: mat(el)["strength"] * el["area"]
    lin = lambda el: mat(el)["density"] * el["area"]
    lc = co["length"] if co else 0.0
    length = n * pr["length"] + (n + 1) * lc
    phi = t.get("packing_factor", PACKING)
    d = math.sqrt(4 * (pr["area"] + se["area"]) / (math.pi * phi))
    circle = math.pi * d * d / 4
    mass = n * (lin(pr) * pr["length"] + lin(se) * se["length"]) + (n + 1) * (lin(co) * lc if co else 0)
    cc = (n + 1) * lc / ea(co) if co else 0.0
    k0 = 1 / (n * pr["length"] / ea(pr) + cc)
    first = min(brk(pr), brk(co)) if co else brk(pr)
    # with a strong connector: every primary breaks at Pp, then the secondaries carry on to Ps
    assert co is None or brk(co) > brk(se)
    slack = se["length"] - pr["length"]
    last = n * se["length"] / ea(se) + cc
    ultimate = brk(se)
    strain = (n * slack + ultimate * last) / length
    kite = p["system"].get("kite")
    return {"length": length, "diameter": d, "density": mass / length / circle,
            "max_tether_force": p["system"]["airborne_force"], "youngs_modulus": k0 * length / circle,
            "min_breaking_strength": first, "breaking_strength": ultimate, "breaking_strain": strain,
            "drag_coefficient": kite.get("tether_drag_coefficient", 1.2) if kite else 1.2}


def conventional(doc):
    """The conventional fields of an awesIO document."""
    t = doc["components"]["tethers"][0]
    s, m = t["structure"], t["structure"]["material"]
    out = {k: s[k] for k in ("length", "diameter", "density", "max_tether_force")}
    out.update({k: m[k] for k in ("youngs_modulus", "breaking_strength", "min_breaking_strength",
                                  "breaking_strain")})
    out["drag_coefficient"] = t["aerodynamics"]["drag_coefficient"]
    return out


def system(doc):
    c = doc["components"]
    return (c["kites"][0]["wing"]["structure"]["mass"],
            c["kites"][0]["wing"]["structure"]["projected_surface_area"],
            c["ground_station"]["structure"]["mass"])


def fields_close(a, b, keys, tol=1e-12):
    bad = [k for k in keys if not close(a[k], b[k], tol)]
    return not bad, ", ".join("%s %r vs %r" % (k, a[k], b[k]) for k in bad)


def export(src, dst):
    r = run("awesio", "export", src, "--out", dst)
    return r.returncode == 0, r.stderr.strip()


def import_(src, dst):
    r = run("awesio", "import", src, "--out", dst)
    return r.returncode == 0, r.stderr.strip()


def roundtrip(tmp):
    keep = ("length", "diameter", "density", "max_tether_force", "youngs_modulus",
            "min_breaking_strength")
    for label, p in problems():
        src = os.path.join(tmp, label + ".yaml")
        dump(p, src)
        a1, p1, a2 = (os.path.join(tmp, label + s) for s in ("-a1.yaml", "-p1.yaml", "-a2.yaml"))
        ok1, e1 = export(src, a1)
        ok2, e2 = import_(a1, p1) if ok1 else (False, "")
        ok3, e3 = export(p1, a2) if ok2 else (False, "")
        check(ok1 and ok2 and ok3, "%s: export, import, export run (%s)" % (label, e1 or e2 or e3))
        if not (ok1 and ok2 and ok3):
            continue
        d1, d2 = load(a1), load(a2)
        h = hand(BASE if label == "kite-100kw" else p)
        ok, why = fields_close(conventional(d1), h, h.keys())
        check(ok, "%s: conventional properties = the hand calculation to 1e-12 %s" % (label, why))
        ok, why = fields_close(conventional(d1), conventional(d2), h.keys())
        check(ok, "%s: export -> import -> export keeps them to 1e-12 %s" % (label, why))
        station = p["system"]["station_mass"]
        kite = p["system"].get("kite")
        want = (p["system"]["airborne_mass"], kite["area"] if kite else 0,
                0 if math.isinf(station) else station)
        check(system(d1) == want and system(d2) == want,
              "%s: the same system (kite mass, area, station mass %s)" % (label, system(d2)))
        check(d1["components"]["tethers"][0][EXT] == d2["components"]["tethers"][0][EXT],
              "%s: the same %s" % (label, EXT))
        study_free = os.path.join(tmp, label + "-physical.yaml")
        dump({k: v for k, v in p.items() if k not in ("design", "pareto", "reliability", "job")},
             study_free)
        c0, c1 = run("check", study_free), run("check", p1)
        check(c0.returncode == 0 and c0.stdout == c1.stdout,
              "%s: the imported problem is the same tailored design (tether check)" % label)
        # without the extension: the conventional tether as a one-cell start
        bare = copy.deepcopy(d1)
        del bare["components"]["tethers"][0][EXT]
        c, pc, c2 = (os.path.join(tmp, label + s) for s in ("-c.yaml", "-pc.yaml", "-c2.yaml"))
        dump(bare, c)
        ok2, e2 = import_(c, pc)
        ok3, e3 = export(pc, c2) if ok2 else (False, "")
        chk = run("check", pc)
        check(ok2 and ok3 and chk.returncode == 0,
              "%s: without %s: import, check and export run (%s)" % (label, EXT, e2 or e3 or chk.stderr))
        if not (ok2 and ok3):
            continue
        dc2 = load(c2)
        v1, v2 = conventional(d1), conventional(dc2)
        ok, why = fields_close(v1, v2, keep)
        check(ok, "%s: the conventional start keeps %s to 1e-12 %s" % (label, ", ".join(keep), why))
        rod = v1["min_breaking_strength"] / (v1["youngs_modulus"] * math.pi * v1["diameter"] ** 2 / 4)
        check(close(v2["breaking_strength"], v1["min_breaking_strength"]) and
              close(v2["breaking_strain"], rod, 1e-12),
              "%s: the rod breaks once, at min_breaking_strength, at strain F/(E A) %r" % (label, rod))
        check(system(dc2)[0] == want[0] and system(dc2)[2] == want[2],
              "%s: the conventional start keeps the kite and station masses" % label)
        bare2 = copy.deepcopy(dc2)
        del bare2["components"]["tethers"][0][EXT]
        c3, pc3, a3 = (os.path.join(tmp, label + s) for s in ("-c3.yaml", "-pc3.yaml", "-a3.yaml"))
        dump(bare2, c3)
        ok = import_(c3, pc3)[0] and export(pc3, a3)[0]
        ok, why = fields_close(v2, conventional(load(a3)), v2.keys()) if ok else (False, "(failed)")
        check(ok, "%s: a second conventional pass is a fixed point %s" % (label, why))
    upstream(tmp)


def upstream(tmp):
    """The upstream example with the breaking load it lacks: a loadable
    problem of its masses, and its rope's properties back on export."""
    doc = load(EXAMPLE)
    doc["components"]["tethers"][0]["structure"]["material"]["min_breaking_strength"] = 14000.0
    src, prob, out = (os.path.join(tmp, "upstream" + s) for s in (".yml", "-p.yaml", "-a.yaml"))
    dump(doc, src)
    ok = import_(src, prob)[0] and run("check", prob).returncode == 0 and export(prob, out)[0]
    check(ok, "the upstream example with a min_breaking_strength imports, checks and exports")
    if not ok:
        return
    p, again = load(prob), conventional(load(out))
    check(p["system"]["airborne_mass"] == 22.8 and math.isinf(p["system"]["station_mass"]) and
          p["system"]["airborne_force"] == 8200.0 and p["tether"]["cells"] == 1,
          "its system: kite 22.8 kg, a fixed anchor (station mass 0), 8200 N")
    s = doc["components"]["tethers"][0]["structure"]
    want = {"length": s["length"], "diameter": s["diameter"], "density": s["density"],
            "youngs_modulus": s["material"]["youngs_modulus"], "min_breaking_strength": 14000.0}
    ok, why = fields_close(again, want, want.keys())
    check(ok, "its rope comes back to 1e-12 %s" % why)


def schema(tmp):
    try:
        import jsonschema
    except ImportError:
        print("SKIP: python3's jsonschema module is missing (Debian: python3-jsonschema)")
        sys.exit(77)
    validator = jsonschema.Draft7Validator(load(SCHEMA))
    jsonschema.Draft7Validator.check_schema(validator.schema)
    errors = lambda doc: [e.message for e in validator.iter_errors(doc)]
    example = load(EXAMPLE)
    check(errors(example) == [], "the upstream example validates %s" % errors(example))
    broken = copy.deepcopy(example)
    del broken["components"]["tethers"][0]["joints"]
    broken["components"]["kites"][0]["wing"]["structure"]["mass"] = -1
    check(len(errors(broken)) == 2, "a broken example does not (%s)" % errors(broken))
    for label, p in problems():
        src, out = os.path.join(tmp, label + ".yaml"), os.path.join(tmp, label + "-a.yaml")
        dump(p, src)
        ok = export(src, out)[0]
        check(ok and errors(load(out)) == [],
              "%s: the export validates %s" % (label, errors(load(out)) if ok else "(no export)"))


MALFORMED = [  # (label, text or a function of the exported document, line, column, words)
    ("not YAML", "metadata: [unclosed\n", 2, 1, "did not find expected"),
    ("empty", "", 1, 1, "empty"),
    ("a list", "- 1\n- 2\n", 1, 1, "mapping"),
    ("no metadata", "components: {}\n", 1, 1, "'metadata' is missing"),
    ("another schema", "metadata: {schema: power_curves_schema.yml}\ncomponents: {}\n", 1, 20,
     "system_schema.yml"),
    ("no tether", lambda d: d["components"].pop("tethers"), None, None, "'components.tethers' is missing"),
    ("older shape", lambda d: d["components"].update(tether=d["components"].pop("tethers")[0]),
     None, None, "older awesIO shape"),
    ("two tethers", lambda d: d["components"]["tethers"].append(d["components"]["tethers"][0]),
     None, None, "holds 2 items"),
    ("unknown type", lambda d: d["components"]["tethers"][0].update(type="steel_cable"), None, None,
     "steel_cable"),
    ("missing length", lambda d: d["components"]["tethers"][0]["structure"].pop("length"), None,
     None, "'components.tethers[0].structure.length' is missing"),
    ("non-numeric diameter", lambda d: d["components"]["tethers"][0]["structure"].update(
        diameter="thick"), None, None, "diameter"),
    ("negative density", lambda d: d["components"]["tethers"][0]["structure"].update(density=-724.0),
     None, None, "density"),
    ("infinite modulus", lambda d: d["components"]["tethers"][0]["structure"]["material"].update(
        youngs_modulus=float("inf")), None, None, "youngs_modulus"),
    ("NaN length", lambda d: d["components"]["tethers"][0]["structure"].update(length=float("nan")),
     None, None, "length"),
    ("no breaking load", lambda d: d["components"]["tethers"][0]["structure"]["material"].pop(
        "min_breaking_strength"), None, None, "neither min_breaking_strength"),
    ("no kite mass", lambda d: d["components"]["kites"][0]["wing"]["structure"].pop("mass"), None,
     None, "structure.mass' is missing"),
    ("zero kite mass", lambda d: d["components"]["kites"][0]["wing"]["structure"].update(mass=0),
     None, None, "airborne mass must be > 0"),
]


def errors_mode(tmp):
    base = os.path.join(tmp, "base.yaml")
    ok, _ = export(os.path.join("problems", "kite-100kw.yaml"), base)
    check(ok, "export of the bundled kite")
    doc = load(base)
    bare = copy.deepcopy(doc)
    del bare["components"]["tethers"][0][EXT]
    bare["components"]["tethers"][0]["structure"]["material"].pop("breaking_strength")
    cases = list(MALFORMED)
    # the extension read by the problem loader: its own error, in this file
    cases.append(("extension: cells -1", None, None, None, "cells"))
    cases.append(("upstream example (no breaking strength)", open(EXAMPLE).read(), 55, 11,
                  "neither min_breaking_strength"))
    for label, edit, line, column, words in cases:
        path, out = os.path.join(tmp, "bad.yaml"), os.path.join(tmp, "bad-out.yaml")
        if isinstance(edit, str):
            with open(path, "w") as f:
                f.write(edit)
        elif edit is None:
            d = copy.deepcopy(doc)
            d["components"]["tethers"][0][EXT]["tether"]["cells"] = -1
            dump(d, path)
            line, column = find(path, "cells: -1")
        else:
            d = copy.deepcopy(bare)
            edit(d)
            dump(d, path)
        r = run("awesio", "import", path, "--out", out)
        m = re.match(r"^%s:(\d+):(\d+): error: (.*)" % re.escape(path), r.stderr)
        where = m and (line is None or (int(m.group(1)), int(m.group(2))) == (line, column))
        check(r.returncode == 2 and bool(where) and words in r.stderr and not os.path.exists(out),
              "%s: exit 2 at file:line:column, no output (%s)" % (label, r.stderr.strip()))
    # the output may not be the input; an export needs material elements
    r = run("awesio", "import", base, "--out", base)
    check(r.returncode == 2 and "is the input file" in r.stderr, "--out equal to the input is refused")
    direct = copy.deepcopy(BASE)
    direct["tether"]["primary"] = {"axial_rigidity": 1.65e6, "breaking_load": 4.5e4,
                                   "linear_density": 0.0146, "length": 4.9}
    src, out = os.path.join(tmp, "direct.yaml"), os.path.join(tmp, "direct-out.yaml")
    dump(direct, src)
    r = run("awesio", "export", src, "--out", out)
    check(r.returncode == 2 and "material and area" in r.stderr and not os.path.exists(out),
          "export of a tether given directly: exit 2, no output (%s)" % r.stderr.strip())


def find(path, text):
    for i, row in enumerate(open(path), 1):
        if text in row:
            return i, row.index(text.split(":")[1].strip()) + 1
    return None, None


with tempfile.TemporaryDirectory() as tmp:
    {"roundtrip": roundtrip, "schema": schema, "errors": errors_mode}[MODE](tmp)
sys.exit(CHECKS.summary())
