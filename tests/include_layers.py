#!/usr/bin/env python3
"""include_layers.py SRC: the include graph of the library and the CLI.

Checks, and prints one line per check, ending with "N passed, N failed":
- every module (a .h/.c pair, or the files of one split by concern:
  PARTS) sits in one layer, and includes only
  modules of its own layer or below:
    cli -> file jobs -> reviews -> reports -> jobs -> study -> design -> models -> chain/output -> status;
- the module graph has no cycle;
- a model's own header (exact.h, approx.h, lumped.h: every module named in
  the table of src/model.c) is included only by its own model (model.h is
  how everything else reaches a model);
- no `&tt_model_<name>` of a registered model outside src/model.c (models
  are chosen by role or by name through the table, never by identity);
- no second model enum or name table survives (model.c's table is the one).
"""
import os
import re
import sys

LAYERS = [
    ("status", ["status", "numfmt", "sha256", "rng", "special", "arc", "versions", "atomic_file",
                "version", "units", "farm", "utf8", "csv"]),
    ("chain and output", ["chain", "system", "yaml_out", "figure", "schema", "key_rows"]),
    ("quasi-static path", ["path", "strength", "snap"]),
    ("models and physics", ["model", "exact", "approx", "lumped", "history", "problem", "plausibility"]),
    ("design", ["algorithm", "design", "design_point", "run", "sampling"]),
    ("study", ["study", "study_load", "problem_write", "provenance", "problem_load"]),
    ("jobs", ["optimize", "reliability"]),
    ("job reports and sweeps", ["optimize_report", "pareto", "reliability_report"]),
    ("sweep reports", ["pareto_report"]),
    ("reviews", ["review", "review_assess", "review_doc", "review_figures"]),
    ("file jobs", ["job", "job_units"]),
    ("cli", ["cli"]),
]
RANK = {m: i for i, (_, mods) in enumerate(LAYERS) for m in mods}

passed = failed = 0


def check(ok, text):
    global passed, failed
    if ok:
        passed += 1
        print("ok   " + text)
    else:
        failed += 1
        print("FAIL " + text)


# the files of one module split by concern (their headers are internal to it)
PARTS = {"optimize_job": "optimize", "optimize_profile": "optimize", "optimize_recheck": "optimize",
         "optimize_truth": "optimize"}


def module_of(path):
    """src/cli/* is one module, "cli"; the PARTS are their module; elsewhere
    the file's stem."""
    if os.sep + "cli" + os.sep in path:
        return "cli"
    stem = os.path.splitext(os.path.basename(path))[0]
    return PARTS.get(stem, stem)


def main():
    src = sys.argv[1]
    files = []
    for root, _, names in os.walk(src):
        files += [os.path.join(root, n) for n in names if n.endswith((".c", ".h"))]
    local = {os.path.basename(f) for f in files} | {"version.h"}
    edges = {}
    includes = {}
    for f in sorted(files):
        text = open(f, encoding="utf-8").read()
        incs = [h for h in re.findall(r'#include "([^"]+)"', text) if h in local]
        includes[f] = incs
        a = module_of(f)
        check(a in RANK, "%s belongs to a layer (%s)" % (os.path.relpath(f, src), a))
        for h in incs:
            b = module_of(h) if h != "cli.h" else "cli"
            if b == a:
                continue
            edges.setdefault(a, set()).add(b)
            if a in RANK and b in RANK and RANK[b] > RANK[a]:
                check(False, "%s includes %s: %s is above %s" % (
                    os.path.relpath(f, src), h, LAYERS[RANK[b]][0], LAYERS[RANK[a]][0]))
    against = 0
    for a, bs in edges.items():
        against += sum(1 for b in bs if a in RANK and b in RANK and RANK[b] > RANK[a])
    check(against == 0, "no include runs against the layering (%d module edges)" %
          sum(len(b) for b in edges.values()))
    # cycles
    state, cycles = {}, []

    def visit(u, stack):
        state[u] = 1
        stack.append(u)
        for v in sorted(edges.get(u, ())):
            if state.get(v) == 1:
                cycles.append(stack[stack.index(v):] + [v])
            elif not state.get(v):
                visit(v, stack)
        stack.pop()
        state[u] = 2

    for u in sorted(edges):
        if not state.get(u):
            visit(u, [])
    check(not cycles, "the module graph has no cycle%s" %
          ("" if not cycles else ": " + "; ".join(" -> ".join(c) for c in cycles)))
    # the models' own headers, and no model by identity
    table = open(os.path.join(src, "model.c"), encoding="utf-8").read()
    models = re.findall(r"^  X\(([a-z0-9_]+)\)", table, re.M)
    check(len(models) >= 3, "the model table names %d models (%s)" % (len(models), ", ".join(models)))
    for name in models:
        header, owner = name + ".h", name + ".c"
        users = sorted(os.path.relpath(f, src) for f, incs in includes.items()
                       if header in incs and os.path.basename(f) not in (header, owner))
        check(not users, "%s is included only by %s%s" % (
            header, owner, "" if not users else " (also by " + ", ".join(users) + ")"))
    identity = re.compile(r"&\s*tt_model_(%s)\b" % "|".join(models))
    by_identity = []
    for f in sorted(files):
        if os.path.relpath(f, src) == "model.c":
            continue
        for number, line in enumerate(open(f, encoding="utf-8"), 1):
            if identity.search(line):
                by_identity.append("%s:%d" % (os.path.relpath(f, src), number))
    check(not by_identity, "no &tt_model_<name> outside model.c%s" %
          ("" if not by_identity else ": " + ", ".join(by_identity)))
    # one model table
    stray = []
    for f in files:
        text = open(f, encoding="utf-8").read()
        for token in ("TT_MODEL_APPROX", "TT_MODEL_EXACT", "CLI_MODEL_"):
            if token in text:
                stray.append("%s (%s)" % (os.path.relpath(f, src), token))
    check(not stray, "one model table: no model enum elsewhere%s" %
          ("" if not stray else ": " + ", ".join(stray)))
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
